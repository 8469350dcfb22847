// README's table of option ranges says what `sdm CMD --help` says (which prints the ranges the
// checks use, and the defaults of the options that print theirs), row for row, and lists every
// option that has a range.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "support/test_support.h"

using namespace sdm::test;

namespace {

using Option = std::pair<std::string, std::string>;  // (command, option)
using Ranges = std::map<Option, std::string>;         // -> range

// Rows "| `fit` | `--eta0` | 0.001 to 1000 | 1 |" of README's "Option ranges" table: the ranges,
// and in `defaults` the last column.
Ranges readmeRanges(std::map<Option, std::string>& defaults) {
  std::istringstream readme(readFile(std::filesystem::path(SDM_SOURCE_DIR) / "README.md"));
  const std::regex row(R"(^\| `([a-z]+)` \| `(--[a-z0-9-]+)` \| ([^|]+?) \| ([^|]+?) \|$)");
  Ranges ranges;
  std::string line;
  std::smatch m;
  while (std::getline(readme, line))
    if (std::regex_match(line, m, row)) ranges[{m[1], m[2]}] = m[3], defaults[{m[1], m[2]}] = m[4];
  return ranges;
}

// Help lines "  --eta0 FLOAT:0.001 to 1000  Selections ..." (CLI11 writes TYPE:range, then
// "=default" for an option that prints its default: those land in `defaults`).
Ranges helpRanges(const std::string& command, std::map<Option, std::string>& defaults) {
  const CommandResult help = runSdm(command + " --help");
  REQUIRE(help.exitCode == 0);
  const std::regex option(R"((--[a-z0-9-]+) [A-Z]+:(.*? to [^\s=]+)(=(\S+))?)");
  Ranges ranges;
  std::istringstream lines(help.out);
  std::string line;
  std::smatch m;
  while (std::getline(lines, line))
    if (std::regex_search(line, m, option)) {
      ranges[{command, m[1]}] = m[2];
      if (m[4].matched) defaults[{command, m[1]}] = m[4];
    }
  return ranges;
}

}  // namespace

TEST_CASE("README's option ranges are the ones sdm checks", "[cli][options][docs]") {
  std::map<Option, std::string> documentedDefaults, printedDefaults;
  const Ranges documented = readmeRanges(documentedDefaults);
  REQUIRE(documented.size() > 20);
  Ranges checked;
  for (const char* command : {"fit", "eval", "average", "render", "primitive", "convert", "info", "devices"})
    for (const auto& [key, range] : helpRanges(command, printedDefaults)) checked[key] = range;
  // sdm batch takes fit's options with fit's ranges and defaults (README says so once); its own
  // options have rows of their own.
  std::map<Option, std::string> batchDefaults;
  for (const auto& [key, range] : helpRanges("batch", batchDefaults)) {
    const Option asFit{"fit", key.second};
    if (checked.count(asFit)) {
      INFO("sdm batch --help: " << key.second);
      CHECK(checked.at(asFit) == range);
      CHECK(batchDefaults.count(key) == printedDefaults.count(asFit));
      if (batchDefaults.count(key) && printedDefaults.count(asFit)) CHECK(batchDefaults.at(key) == printedDefaults.at(asFit));
      continue;
    }
    checked[key] = range;
    if (batchDefaults.count(key)) printedDefaults[key] = batchDefaults.at(key);
  }
  // A default the code prints (from the one place it is defined) is the README's.
  CHECK(printedDefaults.size() >= 4);
  for (const auto& [key, value] : printedDefaults) {
    INFO("sdm " << key.first << " --help: " << key.second << " default " << value);
    REQUIRE(documentedDefaults.count(key) == 1);
    CHECK(documentedDefaults.at(key) == value);
  }
  for (const auto& [key, range] : documented) {
    INFO("README: " << key.first << " " << key.second << " " << range);
    REQUIRE(checked.count(key) == 1);
    CHECK(checked.at(key) == range);
  }
  for (const auto& [key, range] : checked) {
    INFO("sdm " << key.first << " --help: " << key.second << " " << range);
    CHECK(documented.count(key) == 1);
  }
}
