// checkNumber, the check behind every numeric option (tools/sdm/number_range.h).
#include <catch2/catch.hpp>

#include "number_range.h"

using namespace sdm::cli;

namespace {

bool accepted(const NumberRange& range, const std::string& text) { return checkNumber(range, text).empty(); }

}  // namespace

TEST_CASE("NaN, infinities, overflow and words are never numbers in range", "[cli][options]") {
  const NumberRange any(-1e30, 1e30, false);
  for (const char* text : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "1e999", "-1e999", "", " ", "abc", "5abc", "1,5", "--1"}) {
    INFO("'" << text << "'");
    CHECK_FALSE(accepted(any, text));
  }
  CHECK(accepted(any, "-1e29"));
  CHECK(accepted(any, "+2.5"));
  CHECK(accepted(any, "1e-300"));
}

TEST_CASE("whole-number ranges take signs and digits only, exactly up to 2^64 - 1", "[cli][options]") {
  const NumberRange seed(0, 18446744073709551615.0L, true);
  CHECK(accepted(seed, "0"));
  CHECK(accepted(seed, "+7"));
  CHECK(accepted(seed, "18446744073709551615"));
  CHECK_FALSE(accepted(seed, "18446744073709551616"));
  CHECK_FALSE(accepted(seed, "-1"));
  CHECK_FALSE(accepted(seed, "-0x1"));
  for (const char* text : {"1.0", "1e3", "0x10", "1.5", "-", "+"}) {
    INFO("'" << text << "'");
    CHECK_FALSE(accepted(seed, text));
  }
}

TEST_CASE("fractional ranges include their ends as written", "[cli][options]") {
  const NumberRange eta0(0.001, 1000, false);
  CHECK(accepted(eta0, "0.001"));  // read in long double it is just below the double 0.001
  CHECK(accepted(eta0, "1000"));
  CHECK(accepted(eta0, "1e3"));
  CHECK_FALSE(accepted(eta0, "0.000999"));
  CHECK_FALSE(accepted(eta0, "1000.001"));
  CHECK_FALSE(accepted(eta0, "0"));
}

TEST_CASE("the automatic value is accepted besides the range, and said so", "[cli][options]") {
  const NumberRange pull(0, 100000, true, -1);
  CHECK(accepted(pull, "-1"));
  CHECK(accepted(pull, "0"));
  CHECK_FALSE(accepted(pull, "-2"));
  CHECK(checkNumber(pull, "-2") == "must be -1 (automatic) or a whole number from 0 to 100000, got '-2'");
  CHECK(describe(pull) == "-1 (automatic) or 0 to 100000");
  const NumberRange sphereEta(0, 1000, false, -1);
  CHECK(accepted(sphereEta, "-1"));
  CHECK(accepted(sphereEta, "-1.0"));
  CHECK_FALSE(accepted(sphereEta, "-0.5"));
  CHECK(checkNumber(NumberRange(0, 1, false), "nan") == "must be a number from 0 to 1, got 'nan'");
}
