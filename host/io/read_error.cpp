#include "io/read_error.h"

#include "core/errors.h"

namespace sdm {

void throwReadError(const std::filesystem::path& file, std::string_view what, std::string_view where) {
  std::string message = file.string();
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
