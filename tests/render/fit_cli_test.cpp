// `sdm fit --preview` and `sdm fit --progress` through the command line.
#include <catch2/catch.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "picture_checks.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;

namespace {

// A fit that takes a fraction of a second.
const std::string kSmallFit = "fit sphere:L2 ellipsoid:L3 --seed 3 ";

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST_CASE("sdm fit --preview writes before | after | error as one PNG", "[render][cli][fit]") {
  const auto dir = scratchDir("fit-preview");
  const auto png = dir / "preview.png";
  const CommandResult result =
      runSdm(kSmallFit + "-o " + shellQuote((dir / "fit.obj").string()) + " --preview " + shellQuote(png.string()));
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  const PngHeader header = pngHeader(readFile(png));
  CHECK(header.signature);
  CHECK(header.width == 3 * 512);
  CHECK(header.height > 512);  // and the colour bar underneath
  const Image image = readPng(png);
  for (int panel = 0; panel < 3; ++panel) {
    int drawn = 0;
    for (int y = 0; y < 512; ++y)
      for (int x = 0; x < 512; ++x) drawn += !isBackground(image.get(panel * 512 + x, y));
    CHECK(drawn > 512 * 512 / 20);
  }
}

TEST_CASE("sdm fit --preview refuses a non-PNG name before fitting", "[render][cli][fit][bad-input]") {
  const auto dir = scratchDir("fit-preview-bad");
  const auto mesh = dir / "fit.obj";
  const CommandResult result = runSdm(kSmallFit + "-o " + shellQuote(mesh.string()) + " --preview " +
                                      shellQuote((dir / "preview.obj").string()));
  CHECK(result.exitCode == 2);
  CHECK_THAT(result.err, Catch::Contains("--preview"));
  CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
  CHECK_FALSE(std::filesystem::exists(mesh));
  CHECK_FALSE(std::filesystem::exists(dir / "preview.obj"));
}

TEST_CASE("sdm fit --progress json: every progress line parses, every phase ends at 1", "[render][cli][fit][progress]") {
  const auto dir = scratchDir("fit-progress");
  const CommandResult result = runSdm(kSmallFit + "-o " + shellQuote((dir / "fit.obj").string()) + " --progress json");
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  std::map<std::string, double> lastFraction;
  std::vector<std::string> order;
  for (const std::string& line : linesOf(result.err)) {
    if (line.empty() || line.front() != '{') continue;  // the command's own log lines
    nlohmann::json j;
    REQUIRE_NOTHROW(j = nlohmann::json::parse(line));
    const std::string phase = j.at("phase");
    const double fraction = j.at("fraction");
    CHECK(fraction >= 0.0);
    CHECK(fraction <= 1.0);
    CHECK(j.at("elapsed_s").get<double>() >= 0.0);
    CHECK(j.at("rate").is_number());
    CHECK(j.at("unit").is_string());
    if (!lastFraction.count(phase)) order.push_back(phase);
    lastFraction[phase] = fraction;
  }
  REQUIRE_FALSE(order.empty());
  CHECK(order.front() == "learning");
  for (const auto& [phase, fraction] : lastFraction) {
    INFO(phase);
    CHECK(fraction == 1.0);
  }
}

TEST_CASE("sdm fit --progress auto and none print no progress into a pipe", "[render][cli][fit][progress]") {
  const auto dir = scratchDir("fit-progress-quiet");
  for (const std::string mode : {"auto", "none"}) {
    const CommandResult result = runSdm(kSmallFit + "-o " + shellQuote((dir / "fit.obj").string()) + " --progress " + mode);
    INFO(mode << ": " << result.err);
    REQUIRE(result.exitCode == 0);
    CHECK(result.err.find('\r') == std::string::npos);
    CHECK(result.err.find('{') == std::string::npos);
  }
  const CommandResult bad = runSdm(kSmallFit + "-o " + shellQuote((dir / "fit.obj").string()) + " --progress loud");
  CHECK(bad.exitCode == 2);
  CHECK_THAT(bad.err, Catch::Contains("auto, json or none"));
}
