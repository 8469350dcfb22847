#pragma once
// Numbers in the text formats: locale-independent, whole-token parsing (std::from_chars) and the
// shortest text that reads back to the same bits, so text round trips are exact.
#include <cstdint>
#include <string>
#include <string_view>

namespace sdm {

/// Each parses the whole token or fails (returns false): "1.5x", "" and "1,5" are not numbers.
/// A leading '+' is accepted; "inf" and "nan" are accepted by the floating-point parsers.
bool parseFloat(std::string_view token, float& value);
bool parseDouble(std::string_view token, double& value);
bool parseUnsigned(std::string_view token, std::uint64_t& value);
bool parseSigned(std::string_view token, std::int64_t& value);

/// True when the token is written as an integer ("255"), not as a fraction ("1.0", "1e2").
bool looksLikeInteger(std::string_view token);

void appendFloat(std::string& out, float value);    // shortest text that reads back as `value`
void appendDouble(std::string& out, double value);  // same, for doubles
void appendInteger(std::string& out, std::int64_t value);
void appendUnsigned(std::string& out, std::uint64_t value);

}  // namespace sdm
