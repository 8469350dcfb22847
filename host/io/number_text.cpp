#include "io/number_text.h"

#include <charconv>

namespace sdm {
namespace {

std::string_view withoutPlus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  return token;
}

template <typename T>
bool parseWhole(std::string_view token, T& value) {
  token = withoutPlus(token);
  const char* end = token.data() + token.size();
  const auto [ptr, error] = std::from_chars(token.data(), end, value);
  return error == std::errc() && ptr == end && !token.empty();
}

template <typename T>
void appendWithToChars(std::string& out, T value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace

bool parseFloat(std::string_view token, float& value) {
  return parseWhole(token, value);
}
bool parseDouble(std::string_view token, double& value) {
  return parseWhole(token, value);
}
bool parseUnsigned(std::string_view token, std::uint64_t& value) {
  return parseWhole(token, value);
}
bool parseSigned(std::string_view token, std::int64_t& value) {
  return parseWhole(token, value);
}

bool looksLikeInteger(std::string_view token) {
  token = withoutPlus(token);
  if (!token.empty() && token[0] == '-') token.remove_prefix(1);
  if (token.empty()) return false;
  for (char c : token)
    if (c < '0' || c > '9') return false;
  return true;
}

void appendFloat(std::string& out, float value) {
  appendWithToChars(out, value);
}
void appendDouble(std::string& out, double value) {
  appendWithToChars(out, value);
}
void appendInteger(std::string& out, std::int64_t value) {
  appendWithToChars(out, value);
}
void appendUnsigned(std::string& out, std::uint64_t value) {
  appendWithToChars(out, value);
}

}  // namespace sdm
