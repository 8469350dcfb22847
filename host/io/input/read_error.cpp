#include "io/input/read_error.h"

#include "core/errors.h"

namespace sdm {

std::string displayPath(const std::filesystem::path& file) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string text;
  for (const char c : file.native()) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      text += c;
    } else if (c == '\n') {
      text += "\\n";
    } else if (c == '\r') {
      text += "\\r";
    } else if (c == '\t') {
      text += "\\t";
    } else {
      text += "\\x";
      text += kHex[u >> 4];
      text += kHex[u & 0xf];
    }
  }
  return text;
}

void throwReadError(const std::filesystem::path& file, std::string_view what, std::string_view where) {
  std::string message = displayPath(file);
  message += ": ";
  message += what;
  if (!where.empty()) {
    message += " (";
    message += where;
    message += ')';
  }
  throw InputError(message);
}

std::string lineRef(std::size_t line) {
  return "line " + std::to_string(line);
}

std::string quoted(std::string_view token) {
  constexpr std::size_t kMaxShown = 32;
  std::string text = "'";
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    text += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (token.size() > kMaxShown) text += "...";
  return text + "'";
}

}  // namespace sdm
