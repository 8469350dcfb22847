// `sdm fit` refuses bad input with one line and exit 2 before any work.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

using namespace sdm::test;

namespace {
void expectRefusal(const CommandResult& r, const std::string& phrase) {
  INFO("stderr: " << r.err);
  CHECK(r.exitCode == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_THAT(r.err, Catch::Contains(phrase, Catch::CaseSensitive::No));
}
}  // namespace

TEST_CASE("fit refuses what it cannot fit", "[fit][bad-input]") {
  const auto dir = scratchDir("fit-bad-input");
  const std::string out = shellQuote((dir / "out.glb").string());
  writeFile(dir / "open.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n");
  SECTION("a target whose points all lie on one line (an open or genus-1 target is fitted: real_targets_test)") {
    writeFile(dir / "line.obj", "v 0 0 0\nv 1 1 0\nv 2 2 0\nv 3 3 0\nv 4 4 0\nf 1 2 3\nf 3 4 5\n");
    expectRefusal(runSdm("fit sphere:L2 " + shellQuote((dir / "line.obj").string()) + " -o " + out), "on one line");
  }
  SECTION("an open template") {
    expectRefusal(runSdm("fit " + shellQuote((dir / "open.off").string()) + " sphere -o " + out), "open mesh");
  }
  SECTION("a genus-1 template") {
    expectRefusal(runSdm("fit " + shellQuote(cgalMesh("knot1").string()) + " sphere -o " + out), "not genus 0");
  }
  SECTION("a feature index out of range") {
    writeFile(dir / "features.json", R"({"features": [{"vertex": 99999, "point": [0, 0, 0]}]})");
    expectRefusal(runSdm("fit sphere:L2 ellipsoid -o " + out + " --features " + shellQuote((dir / "features.json").string())),
                  "99999");
  }
  SECTION("a malformed feature file") {
    writeFile(dir / "features.json", "{\"features\": [");
    expectRefusal(runSdm("fit sphere:L2 ellipsoid -o " + out + " --features " + shellQuote((dir / "features.json").string())),
                  "JSON");
  }
  SECTION("an unknown method") {
    expectRefusal(runSdm("fit sphere:L2 ellipsoid -o " + out + " --method magic"), "magic");
  }
  SECTION("an unknown density, or the feature density without the finish it acts in") {
    expectRefusal(runSdm("fit sphere:L2 ellipsoid -o " + out + " --density dense"), "--density: unknown mode 'dense'");
    expectRefusal(runSdm("fit sphere:L2 ellipsoid -o " + out + " --density feature --method paper"), "only --method sdm has");
  }
  CHECK_FALSE(std::filesystem::exists(dir / "out.glb"));
}

TEST_CASE("fit writes the template's content, a report, and never overwrites inputs", "[fit]") {
  const auto dir = scratchDir("fit-cli");
  const auto output = dir / "fit.glb", report = dir / "report.json";
  const CommandResult r = runSdm("fit sphere:L2 ellipsoid -o " + shellQuote(output.string()) + " --report " +
                                 shellQuote(report.string()) + " --seed 3");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const auto json = nlohmann::json::parse(readFile(report));
  CHECK(json["seed"] == 3);
  CHECK(json["quality"]["flipped_faces"] == 0);
  CHECK(json.contains("phases"));
  CHECK(json.contains("parameters"));
  // The output is a valid glTF with the template's 162 vertices and an _ERROR attribute.
  const CommandResult info = runSdm("info " + shellQuote(output.string()));
  CHECK(info.exitCode == 0);
  CHECK_THAT(info.out, Catch::Contains("162"));
  const CommandResult again = runSdm("fit " + shellQuote(output.string()) + " ellipsoid -o " + shellQuote(output.string()));
  CHECK(again.exitCode == 2);
}

TEST_CASE("the fit's report lists the faces left bad by index, as eval --list-defects does", "[fit]") {
  // Plain Kohonen leaves flipped and crossing faces on this small case.
  const auto dir = scratchDir("fit-defects");
  const auto output = dir / "som.glb", report = dir / "report.json";
  const CommandResult r = runSdm("fit sphere:L2 ellipsoid -o " + shellQuote(output.string()) + " --report " +
                                 shellQuote(report.string()) + " --method som --seed 3");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const nlohmann::json quality = nlohmann::json::parse(readFile(report))["quality"];
  REQUIRE(quality["flipped_faces"].get<std::size_t>() > 0);
  REQUIRE(quality["self_intersecting_pairs"].get<std::size_t>() > 0);
  CHECK(quality["flipped_face_list"].size() == quality["flipped_faces"].get<std::size_t>());
  CHECK(quality["self_intersecting_pair_list"].size() == quality["self_intersecting_pairs"].get<std::size_t>());
  const CommandResult eval = runSdm("eval " + shellQuote(output.string()) + " --target ellipsoid --list-defects --json");
  INFO(eval.err);
  REQUIRE(eval.exitCode == 0);
  const nlohmann::json measured = nlohmann::json::parse(eval.out);
  CHECK(measured["flipped_face_list"] == quality["flipped_face_list"]);
  CHECK(measured["self_intersecting_pair_list"] == quality["self_intersecting_pair_list"]);
}
