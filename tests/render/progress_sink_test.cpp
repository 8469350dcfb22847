// The progress sinks of `sdm fit --progress`, fed steps directly.
//
// The sinks live with the command (tools/sdm), which is no library; this binary compiles their
// one source file itself.
#include "../../tools/sdm/progress_sinks.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/errors.h"

using sdm::cli::makeProgressSink;
using namespace std::chrono_literals;

namespace {

std::vector<nlohmann::json> jsonLines(const std::string& text) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    INFO("line: " << line);
    REQUIRE_NOTHROW(lines.push_back(nlohmann::json::parse(line)));
  }
  return lines;
}

void feedTwoPhases(sdm::ProgressSink& sink, int steps) {
  for (int i = 0; i < steps; ++i) sink.step("learning", double(i) / steps, 1000.0 * i, "selections");
  sink.done("learning");
  for (int i = 0; i < steps; ++i) sink.step("relaxing", double(i) / steps);
  sink.done("relaxing");
}

}  // namespace

TEST_CASE("json progress: one object per line, each phase ending at fraction 1", "[progress]") {
  std::ostringstream out;
  auto sink = makeProgressSink("json", out, false, 0ms);  // no throttling: every step shows
  feedTwoPhases(*sink, 5);
  const std::vector<nlohmann::json> lines = jsonLines(out.str());
  REQUIRE(lines.size() == 12);
  CHECK(out.str().rfind(R"({"phase":"learning","fraction":0.0,)", 0) == 0);  // fields in the documented order
  for (const nlohmann::json& line : lines) {
    CHECK(line.at("phase").is_string());
    CHECK(line.at("fraction").is_number());
    CHECK(line.at("rate").is_number());
    CHECK(line.at("unit").is_string());
    CHECK(line.at("elapsed_s").get<double>() >= 0.0);
  }
  CHECK(lines[0]["phase"] == "learning");
  CHECK(lines[3]["fraction"] == 0.6);
  CHECK(lines[3]["rate"] == 3000.0);
  CHECK(lines[3]["unit"] == "selections");
  CHECK(lines[5]["phase"] == "learning");
  CHECK(lines[5]["fraction"] == 1.0);
  CHECK(lines[5]["done"] == true);
  CHECK(lines[6]["phase"] == "relaxing");
  CHECK(lines[6]["unit"] == "");
  CHECK(lines[11]["fraction"] == 1.0);
  CHECK(lines[11]["done"] == true);
}

TEST_CASE("json progress is throttled but never loses a phase's end", "[progress]") {
  std::ostringstream out;
  auto sink = makeProgressSink("json", out, false, 1000ms);
  feedTwoPhases(*sink, 10000);
  const std::vector<nlohmann::json> lines = jsonLines(out.str());
  // The first step of each phase and its end, nothing in between (far less than a second here).
  REQUIRE(lines.size() == 4);
  std::map<std::string, double> last;
  for (const nlohmann::json& line : lines) {
    const std::string phase = line["phase"];
    CHECK(line["fraction"].get<double>() >= last[phase]);  // never goes back
    last[phase] = line["fraction"];
  }
  CHECK(last["learning"] == 1.0);
  CHECK(last["relaxing"] == 1.0);

  SECTION("with time passing, steps show again") {
    std::ostringstream slow;
    auto throttled = makeProgressSink("json", slow, false, 20ms);
    for (int i = 0; i < 4; ++i) {
      throttled->step("learning", i / 4.0);
      std::this_thread::sleep_for(30ms);
    }
    throttled->done("learning");
    const std::vector<nlohmann::json> shown = jsonLines(slow.str());
    CHECK(shown.size() == 5);
    CHECK(shown.back()["elapsed_s"].get<double>() >= 0.09);
  }
}

TEST_CASE("json progress ends a phase that never stepped, and clamps odd fractions", "[progress]") {
  std::ostringstream out;
  auto sink = makeProgressSink("json", out, false, 0ms);
  sink->done("untangling");
  sink->step("energy", 7.0);
  sink->step("energy", -1.0);
  sink->step("energy", std::nan(""), std::nan(""), nullptr);
  const std::vector<nlohmann::json> lines = jsonLines(out.str());
  REQUIRE(lines.size() == 4);
  CHECK(lines[0]["phase"] == "untangling");
  CHECK(lines[0]["fraction"] == 1.0);
  CHECK(lines[1]["fraction"] == 1.0);
  CHECK(lines[2]["fraction"] == 0.0);
  CHECK(lines[3]["fraction"] == 0.0);
  CHECK(lines[3]["rate"] == 0.0);
}

TEST_CASE("auto progress draws one line in place on a terminal, nothing elsewhere", "[progress]") {
  std::ostringstream terminal;
  {
    auto sink = makeProgressSink("auto", terminal, true, 0ms);
    sink->step("learning", 0.25, 2.5e6, "selections");
    sink->step("learning", 0.5, 2.5e6, "selections");
    const std::string shown = terminal.str();
    CHECK(shown.find('\n') == std::string::npos);  // redrawn in place, never a new line
    CHECK(shown.rfind('\r') > 0);
    CHECK_THAT(shown, Catch::Contains("learning"));
    CHECK_THAT(shown, Catch::Contains("50%"));
    CHECK_THAT(shown, Catch::Contains("2.5M selections/s"));
    sink->done("learning");
    CHECK(terminal.str().substr(terminal.str().size() - 4) == "\r\033[K");  // cleared at the end
  }
  std::ostringstream pipe;
  auto quiet = makeProgressSink("auto", pipe, false);
  feedTwoPhases(*quiet, 100);
  CHECK(pipe.str().empty());
  std::ostringstream none;
  feedTwoPhases(*makeProgressSink("none", none, true), 100);
  CHECK(none.str().empty());
}

TEST_CASE("a phase whose fraction falls back starts a new clock", "[progress]") {
  std::ostringstream out;
  auto sink = makeProgressSink("json", out, false, 0ms);
  sink->step("relaxing", 0.5);
  std::this_thread::sleep_for(30ms);
  sink->step("relaxing", 0.9);
  sink->step("relaxing", 0.2);  // the next round
  const std::vector<nlohmann::json> lines = jsonLines(out.str());
  REQUIRE(lines.size() == 3);
  CHECK(lines[1]["elapsed_s"].get<double>() >= 0.03);
  CHECK(lines[2]["elapsed_s"].get<double>() < lines[1]["elapsed_s"].get<double>());
}

TEST_CASE("an unknown progress mode is refused", "[progress]") {
  std::ostringstream out;
  CHECK_THROWS_AS(makeProgressSink("loud", out, true), sdm::InputError);
  CHECK_THROWS_WITH(makeProgressSink("loud"), Catch::Contains("--progress") && Catch::Contains("auto, json or none"));
}
