#pragma once
// The check behind every numeric option of the sdm commands. `within(range)` reads the option's
// text before the command does any work and refuses what the range does not hold: NaN and
// infinities always, words, fractions for whole-number options, and values outside
// [lowest, highest] (besides the one value that stands for "automatic", where the option has it).
// CLI11 then throws a ValidationError "--option: ...", which main() turns into exit 2; the range
// is also the option's line in --help. The ranges themselves are in option_ranges.h.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace sdm::cli {

struct NumberRange {
  constexpr NumberRange(long double lowest_, long double highest_, bool whole_,
                        std::optional<long double> automatic_ = std::nullopt)
      : lowest(lowest_), highest(highest_), whole(whole_), automatic(automatic_) {}

  long double lowest, highest;           // inclusive; long double holds every 64-bit integer exactly
  bool whole;                            // whole numbers only
  std::optional<long double> automatic;  // a value outside the range that means "automatic"
};

/// "0 to 1000", "-1 (automatic) or 0 to 10000": the range as help and errors write it.
std::string describe(const NumberRange& range);

/// The message for `text` outside `range` ("must be ..., got 'nan'"), or "" when it is inside.
std::string checkNumber(const NumberRange& range, const std::string& text);

/// The CLI11 validator for `range`.
CLI::Validator within(const NumberRange& range);

}  // namespace sdm::cli
