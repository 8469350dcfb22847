// Morph targets and mesh extras: written as the primitive's POSITION targets with the names in
// extras.targetNames, and a mesh read from glTF that gains its own targets is written fresh.
#include <catch2/catch.hpp>

#include "io/gltf/gltf_accessor.h"
#include "io/gltf/gltf_load.h"
#include "io/gltf/gltf_test_assets.h"
#include "io/mesh_io.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test::gltf;

namespace {

Mesh withTargets(Mesh mesh) {
  std::vector<glm::vec3> up(mesh.vertexCount(), glm::vec3(0.0f, 0.0f, 0.5f)), out = mesh.positions;
  mesh.morphTargets.push_back({"mode_1", up});
  mesh.morphTargets.push_back({"mode_2", out});
  mesh.extrasJson = R"({"sdm_modes": [{"variance_share": 0.75}, {"variance_share": 0.25}]})";
  return mesh;
}

}  // namespace

TEST_CASE("morph targets are written as POSITION targets with their names and the mesh's extras",
          "[io][gltf]") {
  const auto dir = sdm::test::scratchDir("gltf-morph-targets");
  const Mesh mesh = withTargets(makeGridSphere(4, 6));
  for (const char* name : {"targets.glb", "targets.gltf"}) {
    const auto path = dir / name;
    writeMesh(mesh, path);
    const auto document = sdm::gltf::loadGltfDocument(path);
    const auto& gltfMesh = document->json["meshes"][0];
    CHECK(gltfMesh["extras"]["targetNames"] == nlohmann::ordered_json::array({"mode_1", "mode_2"}));
    CHECK(gltfMesh["extras"]["sdm_modes"][1]["variance_share"] == 0.25);
    CHECK(gltfMesh["weights"] == nlohmann::ordered_json::array({0.0, 0.0}));
    const auto& primitive = document->model.meshes.at(0).primitives.at(0);
    REQUIRE(primitive.targets.size() == 2);
    for (std::size_t k = 0; k < 2; ++k) {
      const auto values =
          sdm::gltf::readFloatAccessor(document->model, primitive.targets[k].at("POSITION"), "target", name);
      REQUIRE(values.count == mesh.vertexCount());
      for (std::size_t v = 0; v < values.count; ++v)
        CHECK(glm::vec3(values.values[3 * v], values.values[3 * v + 1], values.values[3 * v + 2]) ==
              mesh.morphTargets[k].positionDisplacements[v]);
    }
    // The mean itself is what the positions say: the targets are not applied.
    CHECK(readMesh(path).positions == mesh.positions);
  }
}

TEST_CASE("a glTF mesh given morph targets of its own is written fresh, without the source's", "[io][gltf]") {
  const auto dir = sdm::test::scratchDir("gltf-morph-targets-source");
  Mesh read = readMesh(saveRichAsset(dir, "rich", Packaging::Glb));
  REQUIRE(
      dynamic_cast<const GltfDocument&>(*read.source).json.contains("skins"));  // it has a skin and a target
  const auto path = dir / "with-targets.glb";
  writeMesh(withTargets(read), path);
  const auto document = sdm::gltf::loadGltfDocument(path);
  CHECK_FALSE(document->json.contains("skins"));
  CHECK(document->json["nodes"].size() == 1);
  CHECK(document->model.meshes.at(0).primitives.at(0).targets.size() == 2);  // ours, not the source's
  CHECK(readMesh(path).texcoords == read.texcoords);
}

TEST_CASE("a morph target of the wrong length or with NaN is refused", "[io][gltf]") {
  const auto dir = sdm::test::scratchDir("gltf-morph-targets-bad");
  Mesh mesh = makeGridSphere(4, 6);
  mesh.morphTargets.push_back({"short", std::vector<glm::vec3>(3, glm::vec3(0.0f))});
  CHECK_THROWS_AS(writeMesh(mesh, dir / "short.glb"), std::invalid_argument);
  mesh.morphTargets[0].positionDisplacements.assign(mesh.vertexCount(), glm::vec3(std::nanf("")));
  CHECK_THROWS_WITH(writeMesh(mesh, dir / "nan.glb"), Catch::Contains("non-finite displacement"));
  CHECK_FALSE(std::filesystem::exists(dir / "nan.glb"));
}
