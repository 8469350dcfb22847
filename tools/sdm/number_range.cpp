#include "number_range.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sdm::cli {
namespace {

std::string numberText(long double value, bool whole) {
  char text[64];
  if (whole) std::snprintf(text, sizeof text, "%.0Lf", value);
  else std::snprintf(text, sizeof text, "%Lg", value);
  return text;
}

// The whole text as a number, or nothing: strtold reads decimal and exponent forms; a whole
// number is a sign and digits only (no "1e3", no "2.0", which CLI11 would not convert either).
std::optional<long double> parseNumber(const std::string& text, bool whole) {
  if (text.empty()) return std::nullopt;
  if (whole) {
    const std::size_t digits = text.front() == '-' || text.front() == '+' ? 1 : 0;
    if (digits == text.size() || text.find_first_not_of("0123456789", digits) != std::string::npos) return std::nullopt;
  }
  errno = 0;
  char* end = nullptr;
  const long double value = std::strtold(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string automaticText(const NumberRange& range) {
  return range.automatic ? numberText(*range.automatic, range.whole) + " (automatic) or " : "";
}

}  // namespace

std::string describe(const NumberRange& range) {
  return automaticText(range) + numberText(range.lowest, range.whole) + " to " + numberText(range.highest, range.whole);
}

std::string checkNumber(const NumberRange& range, const std::string& text) {
  const std::optional<long double> value = parseNumber(text, range.whole);
  // Whole numbers compare exactly in long double; fractions in double, as the ranges are written
  // ("0.001" read as long double is just below the double 0.001).
  auto inside = [&](long double v) {
    if (range.whole) return (v >= range.lowest && v <= range.highest) || v == range.automatic;
    const double d = double(v);
    return (d >= double(range.lowest) && d <= double(range.highest)) || (range.automatic && d == double(*range.automatic));
  };
  if (value && inside(*value)) return "";
  return "must be " + automaticText(range) + (range.whole ? "a whole number from " : "a number from ") +
         numberText(range.lowest, range.whole) + " to " + numberText(range.highest, range.whole) + ", got '" + text + "'";
}

CLI::Validator within(const NumberRange& range) {
  return CLI::Validator([range](std::string& text) { return checkNumber(range, text); }, describe(range), "range");
}

}  // namespace sdm::cli
