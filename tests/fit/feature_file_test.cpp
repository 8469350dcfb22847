// Feature files: what they hold is read exactly, and every number that cannot be what it claims
// (an index past 2^32 - 1, a coordinate no float holds, a number no double holds) is refused
// with the file and the feature, as bad input (exit 2), never taken for something else.
#include "fit/feature_file.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "io/io_test_helpers.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;
using Catch::Matchers::Equals;

namespace {

std::string refusal(const std::filesystem::path& path) {
  INFO(path);
  return sdm::test::inputErrorOf([&] { readFeatureFile(path); });
}

}  // namespace

TEST_CASE("feature files: indices and points are read as written, after a byte-order mark too",
          "[fit][features]") {
  const auto dir = scratchDir("features-read");
  writeFile(dir / "f.json",
            "\xEF\xBB\xBF{\"features\": [{\"vertex\": 4294967295, \"target_vertex\": 7},"
            " {\"vertex\": 0, \"point\": [1e-3, -3.4e38, 2]}]}");
  const auto features = readFeatureFile(dir / "f.json");
  REQUIRE(features.size() == 2);
  CHECK(features[0].vertex == 4294967295u);
  CHECK(features[0].targetVertex == 7u);
  CHECK(features[1].vertex == 0u);
  CHECK_FALSE(features[1].targetVertex);
  CHECK(features[1].point == glm::vec3(1e-3f, -3.4e38f, 2.0f));
}

TEST_CASE("feature files: numbers out of range are refused with the file and the feature",
          "[fit][features]") {
  const auto dir = scratchDir("features-range");
  auto refusalOf = [&](const std::string& name, const std::string& entry) {
    const auto path = dir / name;
    writeFile(path, "{\"features\": [{\"vertex\": 1, \"point\": [0, 0, 0]}, " + entry + "]}");
    return refusal(path);
  };
  const std::string file = (dir / "x.json").string();
  CHECK_THAT(refusalOf("x.json", R"({"vertex": 4294967296, "point": [0, 0, 0]})"),
             Equals(file + ": feature 1: \"vertex\" must be a non-negative integer below 4294967296"));
  CHECK_THAT(refusalOf("x.json", R"({"vertex": 18446744073709551615, "target_vertex": 0})"),
             Equals(file + ": feature 1: \"vertex\" must be a non-negative integer below 4294967296"));
  CHECK_THAT(refusalOf("x.json", R"({"vertex": 2, "target_vertex": 4294967296})"),
             Equals(file + ": feature 1: \"target_vertex\" must be a non-negative integer below 4294967296"));
  CHECK_THAT(refusalOf("x.json", R"({"vertex": -1, "target_vertex": 0})"),
             Equals(file + ": feature 1: \"vertex\" must be a non-negative integer below 4294967296"));
  CHECK_THAT(refusalOf("x.json", R"({"vertex": 2.5, "target_vertex": 0})"),
             Equals(file + ": feature 1 needs an integer \"vertex\""));
  CHECK_THAT(refusalOf("x.json", R"({"vertex": 2, "point": [0, 1e39, 0]})"),
             Equals(file + ": feature 1: \"point\" has a coordinate that is not a finite float"));
  CHECK_THAT(refusalOf("x.json", R"({"vertex": 2, "point": [0, 0, 1e400]})"),
             Equals(file + ": a number too large for a double (feature 1)"));
  CHECK_THAT(refusalOf("x.json", R"({"vertex": 2, "point": [0, 0, -1e400]})"),
             Equals(file + ": a number too large for a double (feature 1)"));

  // The bare-array form counts its features the same way.
  writeFile(dir / "bare.json", R"([{"vertex": 1, "target_vertex": 0}, 7, {"vertex": 1e999}])");
  CHECK_THAT(refusal(dir / "bare.json"),
             Equals((dir / "bare.json").string() + ": a number too large for a double (feature 2)"));
}

TEST_CASE("feature files: a folder is refused as bad input, also through sdm fit", "[fit][features]") {
  const auto dir = scratchDir("features-files");
  std::filesystem::create_directory(dir / "folder.json");
  CHECK_THAT(refusal(dir / "folder.json"),
             Equals((dir / "folder.json").string() + ": is a folder, not a file"));

  // Through the command: exit 2 and the one line, for each kind of refusal.
  writeFile(dir / "huge.json", R"({"features": [{"vertex": 4294967296, "point": [0, 0, 0]}]})");
  writeFile(dir / "overflow.json", R"({"features": [{"vertex": 1, "point": [1e400, 0, 0]}]})");
  for (const char* name : {"folder.json", "huge.json", "overflow.json"}) {
    const auto result = runSdm("fit sphere:L1 ellipsoid -o " + shellQuote((dir / "out.glb").string()) +
                               " --features " + shellQuote((dir / name).string()));
    INFO(result.err);
    CHECK(result.exitCode == 2);
    CHECK_THAT(result.err, Catch::Contains((dir / name).string() + ": "));
    CHECK_FALSE(std::filesystem::exists(dir / "out.glb"));
  }
}
