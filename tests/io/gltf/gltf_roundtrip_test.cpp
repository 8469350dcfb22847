// Writing glTF: read -> write -> read keeps order and attributes; the source document survives.
#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "core/errors.h"
#include "io/gltf/gltf_document.h"
#include "io/gltf/gltf_io.h"
#include "io/gltf/gltf_test_assets.h"
#include "io/mesh_io.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test::gltf;

namespace {

const GltfDocument& documentOf(const Mesh& mesh) {
  return dynamic_cast<const GltfDocument&>(*mesh.source);
}

/// Positions equal up to float rounding of the world <-> local conversions.
void requireSamePositions(const Mesh& a, const Mesh& b) {
  REQUIRE(a.vertexCount() == b.vertexCount());
  for (std::size_t v = 0; v < a.vertexCount(); ++v) {
    const float scale = std::max(1.0f, glm::length(a.positions[v]));
    INFO("vertex " << v);
    REQUIRE(glm::length(a.positions[v] - b.positions[v]) <= 1e-6f * scale);
  }
}

Mesh writeAndRead(const Mesh& mesh, const std::filesystem::path& path) {
  writeMesh(mesh, path);
  return readMesh(path);
}

}  // namespace

TEST_CASE("round trip keeps vertex order, triangles, UVs and colours") {
  const auto dir = sdm::test::scratchDir("gltf-roundtrip-basic");
  const Packaging input = GENERATE(Packaging::DataUri, Packaging::ExternalBin, Packaging::Glb);
  const std::string output = GENERATE(std::string("out.gltf"), std::string("out.glb"));
  OctahedronOptions options;
  options.node = {{"translation", {1, 2, 3}},
                  {"rotation", {0.18257419, 0.36514837, 0.54772256, 0.73029674}},
                  {"scale", {1.5, 0.5, 2}}};
  const Mesh original = readMesh(save(octahedronAsset(options), dir, "in", input));
  const Mesh again = writeAndRead(original, dir / output);
  CHECK(again.triangles == original.triangles);
  requireSamePositions(original, again);
  REQUIRE(again.texcoords.size() == 1);
  CHECK(again.texcoords[0] == original.texcoords[0]);
  REQUIRE(again.colors.size() == 1);
  CHECK(again.colors[0] == original.colors[0]);
  CHECK(again.source->format() == (output == "out.glb" ? MeshFormat::Glb : MeshFormat::Gltf));
  // The node keeps its transform: positions went back into its space.
  const Json json = readDocumentJson(dir / output);
  CHECK(json["nodes"][0]["scale"] == Json({1.5, 0.5, 2}));
  CHECK(json["buffers"].size() == 1);
}

TEST_CASE("moved positions are written in each node's space, a shared mesh copied per node") {
  const auto dir = sdm::test::scratchDir("gltf-roundtrip-instances");
  AssetBuilder asset;
  const Json primitive = octahedronPrimitive(asset);  // first: it adds keys to asset.json
  asset.json["meshes"].push_back(Json::object({{"primitives", Json::array({primitive})}}));
  asset.addNode({{"mesh", 0}, {"rotation", {0, 0, 0.70710678, 0.70710678}}}, true);
  asset.addNode({{"mesh", 0}, {"translation", {0, 5, 0}}, {"scale", {2, 2, 2}}}, true);
  Mesh mesh = readMesh(save(asset, dir, "shared", Packaging::Glb));
  REQUIRE(mesh.vertexCount() == 12);
  // Push every vertex outwards from its instance's centre, differently per instance.
  for (std::size_t v = 0; v < 12; ++v) {
    const glm::vec3 centre = v < 6 ? glm::vec3(0) : glm::vec3(0, 5, 0);
    mesh.positions[v] =
        centre + (mesh.positions[v] - centre) * (v < 6 ? 1.25f : 0.5f) + glm::vec3(0, 0, 0.125f * float(v));
  }
  const Mesh again = writeAndRead(mesh, dir / "moved.glb");
  requireSamePositions(mesh, again);
  CHECK(again.triangles == mesh.triangles);
  const Json json = readDocumentJson(dir / "moved.glb");
  REQUIRE(json["meshes"].size() == 2);
  CHECK(json["nodes"][0]["mesh"] == 0);
  CHECK(json["nodes"][1]["mesh"] == 1);
  CHECK(json["nodes"][1]["translation"] == Json({0, 5, 0}));
}

TEST_CASE("writing back keeps materials, textures, skins, animations, extras and extensions") {
  const auto dir = sdm::test::scratchDir("gltf-roundtrip-rich");
  const Packaging input = GENERATE(Packaging::DataUri, Packaging::ExternalBin, Packaging::Glb);
  const std::string output = GENERATE(std::string("rich-out.gltf"), std::string("rich-out.glb"));
  const auto inputPath = saveRichAsset(dir, "rich", input);
  Mesh mesh = readMesh(inputPath);
  REQUIRE(mesh.vertexCount() == 12);
  for (auto& p : mesh.positions) p *= 1.01f;
  for (auto& n : mesh.normals) n = -n;
  mesh.scalars.push_back({"_ERROR", std::vector<float>(12, 0.25f)});
  writeMesh(mesh, dir / output);
  // Nothing may point outside the output, so it can move anywhere alone.
  std::filesystem::create_directories(dir / "elsewhere");
  std::filesystem::rename(dir / output, dir / "elsewhere" / output);
  const auto outputPath = dir / "elsewhere" / output;

  const Json before = readDocumentJson(inputPath);
  const Json after = readDocumentJson(outputPath);
  for (const char* key :
       {"materials", "textures", "samplers", "skins", "animations", "extras", "extensionsUsed", "scenes"})
    CHECK(after[key] == before[key]);
  REQUIRE(after["nodes"].size() == before["nodes"].size());
  for (std::size_t n = 0; n < before["nodes"].size(); ++n) CHECK(after["nodes"][n] == before["nodes"][n]);
  CHECK(after["meshes"][0]["weights"] == before["meshes"][0]["weights"]);
  CHECK(after["meshes"][0]["primitives"][0]["extras"] == before["meshes"][0]["primitives"][0]["extras"]);
  CHECK(after["meshes"][0]["primitives"][0]["targets"] == before["meshes"][0]["primitives"][0]["targets"]);
  CHECK(after["images"][0]["name"] == "pixel");
  CHECK(after["images"][0]["mimeType"] == "image/png");
  CHECK_FALSE(after["images"][0].contains("uri"));

  const Mesh again = readMesh(outputPath);
  requireSamePositions(mesh, again);
  CHECK(again.triangles == mesh.triangles);
  for (std::size_t v = 0; v < 12; ++v) CHECK(glm::length(again.normals[v] - mesh.normals[v]) < 1e-6f);
  const auto& oldModel = documentOf(mesh).model;
  const auto& newModel = documentOf(again).model;
  // The embedded image is the original file's bytes.
  const auto& image = newModel.images.at(0);
  const auto& view = newModel.bufferViews.at(std::size_t(image.bufferView));
  const auto& data = newModel.buffers[0].data;
  CHECK(std::vector<std::uint8_t>(data.begin() + long(view.byteOffset),
                                  data.begin() + long(view.byteOffset + view.byteLength)) == tinyPng());
  // Every attribute other than POSITION and NORMAL is the very same data, in the same order.
  checkKeptAttributes(oldModel, newModel);
  for (std::size_t m = 0; m < 2; ++m) CHECK(newModel.meshes[m].primitives[0].attributes.count("_ERROR") == 1);
  // _TEMPERATURE came from the file: loaded, kept where it was, not added where it was not.
  CHECK(newModel.meshes[1].primitives[0].attributes.count("_TEMPERATURE") == 0);
  REQUIRE(again.scalars.size() == 2);
}

TEST_CASE("Mesh scalars become custom float attributes") {
  const auto dir = sdm::test::scratchDir("gltf-roundtrip-scalars");
  Mesh mesh = readMesh(save(octahedronAsset(), dir, "in", Packaging::Glb));
  mesh.scalars.push_back({"_ERROR", {0.5f, -1.0f, 2.0f, 0.0f, 1e-7f, 3.25f}});
  const Mesh again = writeAndRead(mesh, dir / "out.gltf");
  const Json json = readDocumentJson(dir / "out.gltf");
  const int accessor = json["meshes"][0]["primitives"][0]["attributes"]["_ERROR"];
  CHECK(json["accessors"][std::size_t(accessor)]["type"] == "SCALAR");
  CHECK(json["accessors"][std::size_t(accessor)]["componentType"] == kFloat);
  REQUIRE(again.scalars.size() == 1);
  CHECK(again.scalars[0].name == "_ERROR");
  CHECK(again.scalars[0].values == mesh.scalars[0].values);

  SECTION("a name without the leading underscore is refused") {
    mesh.scalars[0].name = "ERROR";
    CHECK_THROWS_AS(writeMesh(mesh, dir / "bad.glb"), InputError);
    CHECK_FALSE(std::filesystem::exists(dir / "bad.glb"));
  }
}

TEST_CASE("NORMAL is added only when the mesh has normals") {
  const auto dir = sdm::test::scratchDir("gltf-roundtrip-normals");
  AssetBuilder asset;
  const int position = asset.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
  asset.addMeshNode(Json::array({Json::object({{"attributes", {{"POSITION", position}}}})}));
  Mesh mesh = readMesh(save(asset, dir, "bare", Packaging::Glb));
  REQUIRE(mesh.normals.empty());
  writeMesh(mesh, dir / "bare-out.glb");
  CHECK_FALSE(
      readDocumentJson(dir / "bare-out.glb")["meshes"][0]["primitives"][0]["attributes"].contains("NORMAL"));
  mesh.normals.assign(3, glm::vec3(0, 0, 1));
  const Mesh again = writeAndRead(mesh, dir / "normals-out.glb");
  REQUIRE(again.normals.size() == 3);
  CHECK(again.normals[1] == glm::vec3(0, 0, 1));
}

TEST_CASE("morph targets and KHR_mesh_quantization survive a write") {
  const auto dir = sdm::test::scratchDir("gltf-roundtrip-quantized");
  OctahedronOptions options;
  options.quantized = true;
  const Mesh mesh = readMesh(save(octahedronAsset(options), dir, "quantized", Packaging::Glb));
  const Mesh again = writeAndRead(mesh, dir / "quantized-out.glb");
  requireSamePositions(mesh, again);
  CHECK(again.texcoords[0] == mesh.texcoords[0]);
  CHECK(readDocumentJson(dir / "quantized-out.glb")["extensionsRequired"] == Json({"KHR_mesh_quantization"}));
}

TEST_CASE("a mesh made in memory is written as one node, one mesh, one primitive") {
  const auto dir = sdm::test::scratchDir("gltf-write-fresh");
  const bool large = GENERATE(false, true);  // 76k vertices need 32-bit indices
  const Mesh mesh = large ? makeGridSphere(300, 256) : makeGridSphere(8, 12);
  const std::string name = large ? "large.glb" : "small.gltf";
  const Mesh again = writeAndRead(mesh, dir / name);
  CHECK(again.positions == mesh.positions);
  CHECK(again.triangles == mesh.triangles);
  CHECK(again.texcoords == mesh.texcoords);
  CHECK(again.colors == mesh.colors);
  REQUIRE(again.scalars.size() == 1);
  CHECK(again.scalars[0].values == mesh.scalars[0].values);
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
    REQUIRE(glm::length(again.normals[v] - mesh.normals[v]) < 1e-6f);
  const Json json = readDocumentJson(dir / name);
  CHECK(json["nodes"].size() == 1);
  CHECK(json["meshes"][0]["primitives"].size() == 1);
  const int indices = json["meshes"][0]["primitives"][0]["indices"];
  CHECK(json["accessors"][std::size_t(indices)]["componentType"] == (large ? kUnsignedInt : kUnsignedShort));
}

TEST_CASE("a glTF-sourced mesh whose vertex count changed is written on its own") {
  const auto dir = sdm::test::scratchDir("gltf-write-changed");
  Mesh mesh = readMesh(saveRichAsset(dir, "rich", Packaging::Glb));
  mesh.positions.push_back({9, 9, 9});
  for (auto& set : mesh.texcoords) set.push_back({0, 0});
  for (auto& set : mesh.colors) set.push_back({1, 1, 1, 1});
  for (auto& scalar : mesh.scalars) scalar.values.push_back(0);
  mesh.normals.push_back({0, 0, 1});
  const Mesh again = writeAndRead(mesh, dir / "changed.glb");
  CHECK(again.vertexCount() == 13);
  CHECK(readDocumentJson(dir / "changed.glb")["meshes"].size() == 1);
}

TEST_CASE("non-finite positions are refused on write, leaving no file") {
  const auto dir = sdm::test::scratchDir("gltf-write-nan");
  Mesh mesh = makeGridSphere(4, 4);
  mesh.positions[3].y = NAN;
  CHECK_THROWS_AS(writeMesh(mesh, dir / "nan.glb"), InputError);
  CHECK(std::filesystem::is_empty(dir));
}

TEST_CASE("CGAL meshes round-trip through .glb and .gltf", "[slow]") {
  const auto dir = sdm::test::scratchDir("gltf-roundtrip-cgal");
  const std::string name = GENERATE(std::string("bunny00"), std::string("cow"), std::string("camel"));
  const Mesh off = readMesh(sdm::test::cgalMesh(name));
  REQUIRE(off.faceCount() > 0);
  const Mesh glb = writeAndRead(off, dir / (name + ".glb"));
  CHECK(glb.positions == off.positions);
  CHECK(glb.triangles == off.triangles);
  // Again, now from the glTF source document.
  const Mesh gltf = writeAndRead(glb, dir / (name + ".gltf"));
  CHECK(gltf.positions == off.positions);
  CHECK(gltf.triangles == off.triangles);
}

TEST_CASE("changed UVs and colours are written back, and colours added where the file had none", "[io][gltf]") {
  const auto dir = sdm::test::scratchDir("gltf-roundtrip-uvs");
  Mesh mesh = readMesh(save(octahedronAsset(), dir, "painted", Packaging::Glb));
  REQUIRE(mesh.texcoords.size() == 1);
  REQUIRE(mesh.colors.size() == 1);
  for (glm::vec2& uv : mesh.texcoords[0]) uv = glm::vec2(1.0f) - uv;
  mesh.colors[0][2] = glm::vec4(0.25f, 0.5f, 0.75f, 0.5f);
  const Mesh painted = writeAndRead(mesh, dir / "painted-out.glb");
  CHECK(painted.texcoords == mesh.texcoords);
  CHECK(painted.colors == mesh.colors);

  OctahedronOptions plain;
  plain.colors = false;
  Mesh bare = readMesh(save(octahedronAsset(plain), dir, "bare", Packaging::Glb));
  REQUIRE(bare.colors.empty());
  bare.colors.push_back(std::vector<glm::vec4>(bare.vertexCount(), glm::vec4(0.0f, 1.0f, 0.0f, 1.0f)));
  const Mesh coloured = writeAndRead(bare, dir / "bare-out.glb");
  CHECK(coloured.colors == bare.colors);
  // Unchanged, nothing is added: the file had no colours, and still has none.
  const Mesh unchanged = writeAndRead(readMesh(dir / "bare.glb"), dir / "bare-again.glb");
  CHECK(unchanged.colors.empty());
}
