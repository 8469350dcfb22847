// sdm average refuses what cannot be averaged with one line naming the file or the option,
// exit 2, and no output file; its inputs are never touched.
#include <algorithm>
#include <catch2/catch.hpp>

#include "io/mesh_io.h"
#include "primitives/primitives.h"
#include "shape/shape_test_helpers.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;

namespace {

std::string quote(const std::filesystem::path& path) {
  return shellQuote(path.string());
}

void expectOneLineRefusal(const CommandResult& result, const std::string& phrase) {
  INFO("stderr: " << result.err);
  CHECK(result.exitCode == 2);
  REQUIRE(!result.err.empty());
  CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
  CHECK_THAT(result.err, Catch::Contains(phrase, Catch::CaseSensitive::No));
}

}  // namespace

TEST_CASE("sdm average refuses fits that are not of one template, and broken files",
          "[shape][average][bad-input]") {
  const auto dir = scratchDir("average-bad-input");
  const Mesh sphere = sphereL2();
  const auto a = dir / "a.glb";
  writeMesh(sphere, a);
  const Mesh other = makePrimitive(parsePrimitiveSpec("sphere:L3"));
  const auto coarse = dir / "b.glb";
  writeMesh(other, coarse);
  Mesh flippedMesh = sphere;
  std::swap(flippedMesh.triangles[7].y, flippedMesh.triangles[7].z);
  const auto flipped = dir / "flipped.glb";
  writeMesh(flippedMesh, flipped);
  Mesh fewerFaces = sphere;
  fewerFaces.triangles.pop_back();
  const auto fewer = dir / "fewer.glb";
  writeMesh(fewerFaces, fewer);
  writeFile(dir / "nan.off",
            "OFF\n4 4 0\n0 0 0\n1 0 0\n0 nan 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  writeFile(dir / "empty.glb", "");
  writeFile(dir / "truncated.glb", readFile(a).substr(0, 200));
  writeFile(dir / "not-json.json", "{\"items\": [");
  writeFile(dir / "no-items.json", "{\"results\": []}");
  writeFile(dir / "all-failed.json", R"({"items": [{"name": "x", "status": "failed"}]})");

  struct Case {
    std::string arguments, phrase;
  };
  const std::vector<Case> cases{
      {quote(a) + " " + quote(coarse),
       "b.glb: 642 vertices, but " + a.string() + " has 162 (all fits must come from one template)"},
      {quote(a) + " " + quote(fewer), "fewer.glb: 319 faces, but"},
      {quote(a) + " " + quote(flipped), "flipped.glb: face 7 is"},
      {quote(a) + " " + quote(dir / "nan.off"), "nan.off: "},
      {quote(a) + " " + quote(dir / "empty.glb"), "empty.glb: empty"},
      {quote(a) + " " + quote(dir / "truncated.glb"), "truncated.glb: "},
      {quote(a) + " " + quote(dir / "absent.glb"), "absent.glb: "},
      {quote(a) + " " + quote(a) + " --modes 2", "--modes: 2 asked for, but 2 fits have at most 1"},
      {"--modes 1 " + quote(a), "--modes: 1 asked for, but 1 fit has at most 0"},
      {"", "no fits given"},
      {quote(a) + " --manifest " + quote(dir / "no-items.json"), "not both"},
      {"--manifest " + quote(dir / "not-json.json"), "not-json.json: not JSON"},
      {"--manifest " + quote(dir / "no-items.json"), "no-items.json: no \"items\" array"},
      {"--manifest " + quote(dir / "all-failed.json"), "all-failed.json: no item has status \"ok\""},
      {quote(a) + " --align mirror", "--align"},
      {quote(a) + " --modes -1", "--modes"},
      {quote(a) + " --modes nan", "--modes"},
  };
  const std::string aBytes = readFile(a);
  for (const Case& bad : cases) {
    SECTION(bad.arguments) {
      const auto out = dir / "mean.glb";
      expectOneLineRefusal(runSdm("average " + bad.arguments + " -o " + quote(out)), bad.phrase);
      CHECK_FALSE(std::filesystem::exists(out));
      CHECK(readFile(a) == aBytes);
    }
  }
}

TEST_CASE("sdm average never overwrites an input", "[shape][average][bad-input]") {
  const auto dir = scratchDir("average-overwrite");
  const auto a = dir / "a.glb", b = dir / "b.glb";
  writeMesh(sphereL2(), a);
  writeMesh(sphereL2(), b);
  const std::string before = readFile(b);
  expectOneLineRefusal(runSdm("average " + quote(a) + " " + quote(b) + " -o " + quote(b)),
                       "would overwrite the input");
  CHECK(readFile(b) == before);
  expectOneLineRefusal(
      runSdm("average " + quote(a) + " -o " + quote(dir / "mean.glb") + " --report " + quote(a)),
      "would overwrite the input");
  expectOneLineRefusal(runSdm("average " + quote(a) + " -o " + quote(dir / "mean.stl")), "does not write");
}
