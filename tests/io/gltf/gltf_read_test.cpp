// Reading glTF: packaging, index widths, strides, transforms, quantization, sparse data, modes.
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "io/gltf/gltf_document.h"
#include "io/gltf/gltf_io.h"
#include "io/gltf/gltf_test_assets.h"
#include "io/mesh_io.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test::gltf;

namespace {

bool near(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-5f) {
  return glm::length(a - b) <= tolerance;
}

void requireOctahedron(const Mesh& mesh) {
  REQUIRE(mesh.vertexCount() == 6);
  REQUIRE(mesh.triangles == octahedronTriangles());
  CHECK(mesh.positions == octahedronPositions());
  REQUIRE(mesh.normals.size() == 6);
  CHECK(mesh.normals == octahedronPositions());
  REQUIRE(mesh.texcoords.size() == 1);
  CHECK(mesh.texcoords[0] == octahedronUvs());
  REQUIRE(mesh.colors.size() == 1);
  CHECK(mesh.colors[0] == octahedronColors());
  CHECK(signedVolume(mesh) > 0.0);
}

}  // namespace

TEST_CASE("glTF with an embedded data-URI buffer") {
  const auto dir = sdm::test::scratchDir("gltf-read-embedded");
  const auto path = save(octahedronAsset(), dir, "octahedron", Packaging::DataUri);
  const Mesh mesh = readMesh(path);
  requireOctahedron(mesh);
  REQUIRE(mesh.source != nullptr);
  CHECK(mesh.source->format() == MeshFormat::Gltf);
}

TEST_CASE("glTF with an external .bin buffer") {
  const auto dir = sdm::test::scratchDir("gltf-read-external");
  const auto path = save(octahedronAsset(), dir, "octahedron", Packaging::ExternalBin);
  requireOctahedron(readMesh(path));
}

TEST_CASE("binary .glb") {
  const auto dir = sdm::test::scratchDir("gltf-read-glb");
  const auto path = save(octahedronAsset(), dir, "octahedron", Packaging::Glb);
  const Mesh mesh = readMesh(path);
  requireOctahedron(mesh);
  CHECK(mesh.source->format() == MeshFormat::Glb);
}

TEST_CASE("indices of every width, or none") {
  const auto dir = sdm::test::scratchDir("gltf-read-indices");
  const int indexType = GENERATE(kUnsignedByte, kUnsignedShort, kUnsignedInt);
  INFO("index componentType " << indexType);
  OctahedronOptions options;
  options.indexType = indexType;
  requireOctahedron(readMesh(save(octahedronAsset(options), dir, "indexed", Packaging::Glb)));

  SECTION("no indices: vertices in triangle order") {
    options.indexType = 0;
    const Mesh mesh = readMesh(save(octahedronAsset(options), dir, "unindexed", Packaging::Glb));
    REQUIRE(mesh.vertexCount() == 24);
    REQUIRE(mesh.faceCount() == 8);
    const auto positions = octahedronPositions();
    const auto triangles = octahedronTriangles();
    for (std::size_t t = 0; t < 8; ++t) {
      CHECK(mesh.triangles[t] == glm::uvec3(3 * t, 3 * t + 1, 3 * t + 2));
      for (int k = 0; k < 3; ++k) CHECK(mesh.positions[3 * t + std::size_t(k)] == positions[triangles[t][k]]);
    }
    CHECK(signedVolume(mesh) > 0.0);
  }
}

TEST_CASE("interleaved attributes with byteStride") {
  const auto dir = sdm::test::scratchDir("gltf-read-stride");
  OctahedronOptions options;
  options.interleaved = true;
  requireOctahedron(readMesh(save(octahedronAsset(options), dir, "interleaved", Packaging::DataUri)));
}

TEST_CASE("two primitives of one mesh are concatenated") {
  const auto dir = sdm::test::scratchDir("gltf-read-two-primitives");
  AssetBuilder asset;
  const Json first = octahedronPrimitive(asset);
  const Json second = octahedronPrimitive(asset, {3, 0, 0});
  asset.addMeshNode(Json::array({first, second}));
  const Mesh mesh = readMesh(save(asset, dir, "two", Packaging::Glb));
  REQUIRE(mesh.vertexCount() == 12);
  REQUIRE(mesh.faceCount() == 16);
  for (std::size_t t = 0; t < 8; ++t) {
    CHECK(mesh.triangles[t] == octahedronTriangles()[t]);
    CHECK(mesh.triangles[8 + t] == octahedronTriangles()[t] + glm::uvec3(6));
  }
  CHECK(mesh.positions[6 + 0] == glm::vec3(4, 0, 0));
  const auto& document = dynamic_cast<const GltfDocument&>(*mesh.source);
  REQUIRE(document.instances.size() == 2);
  CHECK(document.instances[1].primitive == 1);
  CHECK(document.instances[1].firstVertex == 6);
}

TEST_CASE("node transforms: TRS and matrix, composed down the hierarchy") {
  const auto dir = sdm::test::scratchDir("gltf-read-transform");
  SECTION("translation, rotation and scale") {
    OctahedronOptions options;
    // Scale 2, then 90 degrees about z, then translate by (1, 2, 3): +x -> (2,0,0) -> (0,2,0) -> (1,4,3).
    options.node = {{"translation", {1, 2, 3}},
                    {"rotation", {0, 0, 0.70710678118654752, 0.70710678118654752}},
                    {"scale", {2, 2, 2}}};
    const Mesh mesh = readMesh(save(octahedronAsset(options), dir, "trs", Packaging::Glb));
    CHECK(near(mesh.positions[0], {1, 4, 3}));   // +x
    CHECK(near(mesh.positions[2], {-1, 2, 3}));  // +y -> (0,2,0) -> (-2,0,0) -> (-1,2,3)
    CHECK(near(mesh.positions[4], {1, 2, 5}));   // +z -> (0,0,2) -> (1,2,5)
    CHECK(near(mesh.normals[0], {0, 1, 0}));     // rotated, still unit length
    CHECK(signedVolume(mesh) > 0.0);
  }
  SECTION("a child under a parent") {
    AssetBuilder asset;
    const Json primitive = octahedronPrimitive(asset);  // first: it adds keys to asset.json
    asset.json["meshes"].push_back(Json::object({{"primitives", Json::array({primitive})}}));
    const int child = asset.addNode({{"mesh", 0}, {"translation", {0, 0, 10}}}, false);
    // Column-major matrix: scale x by 3, translate by (100, 0, 0).
    asset.addNode({{"matrix", {3, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 100, 0, 0, 1}}, {"children", {child}}},
                  true);
    const Mesh mesh = readMesh(save(asset, dir, "hierarchy", Packaging::DataUri));
    CHECK(near(mesh.positions[0], {103, 0, 10}));
    CHECK(near(mesh.positions[4], {100, 0, 11}));
  }
  SECTION("non-uniform scale transforms normals by the inverse transpose") {
    OctahedronOptions options;
    options.node = {{"scale", {4, 1, 1}}};
    const Mesh mesh = readMesh(save(octahedronAsset(options), dir, "stretched", Packaging::Glb));
    // The normal (0,1,0) at +y stays; a slanted normal leans away from the stretched axis.
    CHECK(near(mesh.normals[2], {0, 1, 0}));
    CHECK(std::abs(glm::length(mesh.normals[0]) - 1.0f) < 1e-6f);
  }
  SECTION("a mirroring transform flips winding so faces stay outward") {
    OctahedronOptions options;
    options.node = {{"scale", {-1, 1, 1}}};
    const Mesh mesh = readMesh(save(octahedronAsset(options), dir, "mirrored", Packaging::Glb));
    CHECK(mesh.positions[0] == glm::vec3(-1, 0, 0));
    CHECK(mesh.triangles[0] == glm::uvec3(0, 4, 2));
    CHECK(signedVolume(mesh) > 0.0);
  }
}

TEST_CASE("scene selection") {
  const auto dir = sdm::test::scratchDir("gltf-read-scenes");
  AssetBuilder asset;
  const Json primitive = octahedronPrimitive(asset);  // first: it adds keys to asset.json
  asset.json["meshes"].push_back(Json::object({{"primitives", Json::array({primitive})}}));
  asset.json["nodes"] =
      Json::array({Json::object({{"mesh", 0}}), Json::object({{"mesh", 0}, {"translation", {5, 0, 0}}})});
  SECTION("the default scene") {
    asset.json["scenes"] = Json::array({Json::object({{"nodes", {0}}}), Json::object({{"nodes", {1}}})});
    asset.json["scene"] = 1;
    const Mesh mesh = readMesh(save(asset, dir, "default", Packaging::Glb));
    REQUIRE(mesh.vertexCount() == 6);
    CHECK(mesh.positions[0] == glm::vec3(6, 0, 0));
  }
  SECTION("scene 0 when none is named") {
    asset.json["scenes"] = Json::array({Json::object({{"nodes", {1}}}), Json::object({{"nodes", {0}}})});
    asset.json.erase("scene");
    CHECK(readMesh(save(asset, dir, "first", Packaging::Glb)).positions[0] == glm::vec3(6, 0, 0));
  }
  SECTION("every parentless node when there are no scenes") {
    asset.json.erase("scenes");
    asset.json.erase("scene");
    const Mesh mesh = readMesh(save(asset, dir, "noscene", Packaging::Glb));
    REQUIRE(mesh.vertexCount() == 12);
    CHECK(mesh.positions[6] == glm::vec3(6, 0, 0));
  }
}

TEST_CASE("a mesh drawn by two nodes gives two instances") {
  const auto dir = sdm::test::scratchDir("gltf-read-instances");
  AssetBuilder asset;
  const Json primitive = octahedronPrimitive(asset);  // first: it adds keys to asset.json
  asset.json["meshes"].push_back(Json::object({{"primitives", Json::array({primitive})}}));
  asset.addNode({{"mesh", 0}}, true);
  asset.addNode({{"mesh", 0}, {"translation", {0, 5, 0}}}, true);
  const Mesh mesh = readMesh(save(asset, dir, "twice", Packaging::Glb));
  REQUIRE(mesh.vertexCount() == 12);
  CHECK(mesh.positions[6 + 2] == glm::vec3(0, 6, 0));
  const auto& document = dynamic_cast<const GltfDocument&>(*mesh.source);
  REQUIRE(document.instances.size() == 2);
  CHECK(document.instances[0].mesh == document.instances[1].mesh);
}

TEST_CASE("KHR_mesh_quantization is dequantized") {
  const auto dir = sdm::test::scratchDir("gltf-read-quantized");
  OctahedronOptions options;
  options.quantized = true;
  options.colors = false;
  const Mesh mesh = readMesh(save(octahedronAsset(options), dir, "quantized", Packaging::Glb));
  REQUIRE(mesh.vertexCount() == 6);
  CHECK(mesh.triangles == octahedronTriangles());
  for (std::size_t v = 0; v < 6; ++v) {
    CHECK(near(mesh.positions[v], octahedronPositions()[v], 1e-6f));
    CHECK(near(mesh.normals[v], octahedronPositions()[v], 1e-6f));
    CHECK(std::abs(mesh.texcoords[0][v].x - octahedronUvs()[v].x) < 1.0f / 65535.0f);
  }
}

TEST_CASE("vertex colours: normalized unsigned bytes, RGB gets alpha 1") {
  const auto dir = sdm::test::scratchDir("gltf-read-colors");
  OctahedronOptions options;
  options.colors = false;
  AssetBuilder asset = octahedronAsset(options);
  std::vector<std::uint8_t> rgb(6 * 4, 0);  // VEC3 bytes padded to 4 per element
  for (int v = 0; v < 6; ++v) rgb[4 * v] = std::uint8_t(v * 51), rgb[4 * v + 1] = 255;
  const int view = asset.addView(rgb, 34962, 4);
  asset.json["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] =
      asset.addAccessor(view, kUnsignedByte, 6, "VEC3", true);
  const Mesh mesh = readMesh(save(asset, dir, "colors", Packaging::Glb));
  REQUIRE(mesh.colors.size() == 1);
  CHECK(mesh.colors[0][5] == glm::vec4(1.0f, 1.0f, 0.0f, 1.0f));
  CHECK(mesh.colors[0][1] == glm::vec4(float(51 / 255.0), 1.0f, 0.0f, 1.0f));
}

TEST_CASE("sparse accessors are applied") {
  const auto dir = sdm::test::scratchDir("gltf-read-sparse");
  AssetBuilder asset = octahedronAsset();
  const int indices = asset.addView(std::vector<std::uint16_t>{4, 0});
  const int values = asset.addView(std::vector<float>{0, 0, 2, 0, 0, 0});
  Json& position =
      asset.json["accessors"]
                [std::size_t(int(asset.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"]))];
  position["sparse"] = {{"count", 1},
                        {"indices", {{"bufferView", indices}, {"componentType", kUnsignedShort}}},
                        {"values", {{"bufferView", values}}}};
  position["max"] = {1, 1, 2};
  const Mesh mesh = readMesh(save(asset, dir, "sparse", Packaging::Glb));
  CHECK(mesh.positions[4] == glm::vec3(0, 0, 2));
  CHECK(mesh.positions[0] == glm::vec3(1, 0, 0));
}

TEST_CASE("triangle strips and fans become triangles") {
  const auto dir = sdm::test::scratchDir("gltf-read-modes");
  AssetBuilder asset;
  // A unit square in z = 0 seen from +z: 0 (0,0) 1 (1,0) 2 (0,1) 3 (1,1).
  const int position = asset.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3", true);
  SECTION("strip") {
    asset.addMeshNode(Json::array({Json::object({{"attributes", {{"POSITION", position}}}, {"mode", 5}})}));
    const Mesh mesh = readMesh(save(asset, dir, "strip", Packaging::Glb));
    REQUIRE(mesh.triangles == std::vector<glm::uvec3>{{0, 1, 2}, {1, 3, 2}});
  }
  SECTION("fan") {
    const int order = asset.addIndices({0, 1, 3, 2}, kUnsignedByte);
    asset.addMeshNode(Json::array(
        {Json::object({{"attributes", {{"POSITION", position}}}, {"indices", order}, {"mode", 6}})}));
    const Mesh mesh = readMesh(save(asset, dir, "fan", Packaging::Glb));
    REQUIRE(mesh.triangles == std::vector<glm::uvec3>{{1, 3, 0}, {3, 2, 0}});
  }
  SECTION("points and lines are skipped beside triangles") {
    asset.addMeshNode(Json::array({Json::object({{"attributes", {{"POSITION", position}}}, {"mode", 1}}),
                                   Json::object({{"attributes", {{"POSITION", position}}}, {"mode", 4}})}));
    const Mesh mesh = readMesh(save(asset, dir, "mixed", Packaging::Glb));
    CHECK(mesh.vertexCount() == 3 + 1);
  }
}

TEST_CASE("NaN and infinite positions are loaded as they are") {
  const auto dir = sdm::test::scratchDir("gltf-read-nan");
  AssetBuilder asset;
  const int position = asset.addFloats({NAN, 0, 0, INFINITY, 0, 0, 0, 1, 0}, "VEC3");
  asset.addMeshNode(Json::array({Json::object({{"attributes", {{"POSITION", position}}}})}));
  const Mesh mesh = readMesh(save(asset, dir, "nan", Packaging::Glb));
  REQUIRE(mesh.vertexCount() == 3);
  CHECK(std::isnan(mesh.positions[0].x));
  CHECK(std::isinf(mesh.positions[1].x));
}

TEST_CASE("custom scalar attributes are loaded as Mesh scalars") {
  const auto dir = sdm::test::scratchDir("gltf-read-scalars");
  AssetBuilder asset = octahedronAsset();
  asset.json["meshes"][0]["primitives"][0]["attributes"]["_ERROR"] =
      asset.addFloats({0, 1, 2, 3, 4, 5}, "SCALAR");
  const Mesh mesh = readMesh(save(asset, dir, "scalars", Packaging::Glb));
  REQUIRE(mesh.scalars.size() == 1);
  CHECK(mesh.scalars[0].name == "_ERROR");
  CHECK(mesh.scalars[0].values == std::vector<float>{0, 1, 2, 3, 4, 5});
}
