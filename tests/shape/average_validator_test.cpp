// The mean with its morph targets, as .glb and as .gltf, passes the Khronos glTF validator.
#include <catch2/catch.hpp>

#include "io/mesh_io.h"
#include "shape/shape_test_helpers.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;

TEST_CASE("sdm average's glTF output passes the Khronos validator", "[shape][average][validator]") {
  const std::filesystem::path tool = std::filesystem::path(SDM_SOURCE_DIR) / "tools" / "gltf-validator";
  if (!std::filesystem::exists(tool / "node_modules" / "gltf-validator" / "package.json"))
    FAIL("the Khronos glTF validator is not installed in "
         << tool << ": run tools/setup (it runs npm install there)");
  const auto dir = scratchDir("average-validator");
  Mesh sphere = sphereL2();
  std::vector<glm::vec2> uvs;
  for (const glm::vec3& p : sphere.positions) uvs.push_back({p.x, p.y});
  sphere.texcoords.push_back(uvs);
  const std::vector<glm::vec3> d = bumpField(sphere.positions);
  std::string fits;
  for (int i = 0; i < 4; ++i) {
    const auto path = dir / ("fit" + std::to_string(i) + ".glb");
    writeWithPositions(sphere,
                       moved(displaced(sphere.positions, d, float(i) - 1.5f), rotation({0, 0, 1}, 10.0 * i),
                             {0, 0, 0.1 * i}),
                       path);
    fits += ' ';  // a char, not " " + ...: that trips GCC 12's -Wrestrict
    fits += shellQuote(path.string());
  }
  std::string command = shellQuote(SDM_NODE_PATH) + " " + shellQuote((tool / "validate.mjs").string());
  for (const char* name : {"mean.glb", "mean.gltf"}) {
    const auto out = dir / name;
    const CommandResult result =
        runSdm("average" + fits + " -o " + shellQuote(out.string()) + " --align similarity --modes 3");
    INFO(result.err);
    REQUIRE(result.exitCode == 0);
    REQUIRE(readMorphTargets(out).displacements.size() == 3);
    command += ' ';
    command += shellQuote(out.string());
  }
  const CommandResult result = runCommand(command);
  INFO(result.out << result.err);
  CHECK(result.out.find(" 0 errors") != std::string::npos);
  REQUIRE(result.exitCode == 0);
}
