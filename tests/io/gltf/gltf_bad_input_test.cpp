// Bad glTF input: every case is an InputError naming the file, never a crash, hang or huge allocation.
#include <catch2/catch.hpp>
#include <functional>
#include <random>

#include "core/errors.h"
#include "io/gltf/gltf_io.h"
#include "io/gltf/gltf_test_assets.h"
#include "io/mesh_io.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test::gltf;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

std::string u32(std::uint32_t value) {
  std::string out;
  for (int i = 0; i < 4; ++i) out += char(value >> (8 * i) & 0xFF);
  return out;
}

/// Reads `path`, requiring an InputError whose message starts with the path and contains `what`.
void requireRefused(const std::filesystem::path& path, const std::string& what) {
  try {
    readMesh(path);
    FAIL("no error for " << path);
  } catch (const InputError& error) {
    const std::string message = error.what();
    INFO(message);
    CHECK_THAT(message, StartsWith(path.string() + ": "));
    CHECK_THAT(message, Contains(what));
    CHECK(message.find('\n') == std::string::npos);
  }
}

AssetBuilder withJson(const std::function<void(Json&)>& edit) {
  AssetBuilder asset = octahedronAsset();
  edit(asset.json);
  return asset;
}

}  // namespace

TEST_CASE("a truncated .glb is refused") {
  const auto dir = sdm::test::scratchDir("gltf-bad-truncated");
  const auto good = save(octahedronAsset(), dir, "good", Packaging::Glb);
  const std::string bytes = sdm::test::readFile(good);
  sdm::test::writeFile(dir / "half.glb", bytes.substr(0, bytes.size() / 2));
  requireRefused(dir / "half.glb", "truncated");
  sdm::test::writeFile(dir / "header.glb", bytes.substr(0, 10));
  requireRefused(dir / "header.glb", "truncated");

  SECTION("truncations anywhere fail cleanly") {
    // Every cut inside the header and JSON chunk header, then cuts spread over the rest.
    std::vector<std::size_t> lengths;
    for (std::size_t length = 1; length < 40; ++length) lengths.push_back(length);
    for (std::size_t length = 40; length < bytes.size(); length += 37) lengths.push_back(length);
    lengths.push_back(bytes.size() - 1);
    for (const std::size_t length : lengths) {
      sdm::test::writeFile(dir / "cut.glb", bytes.substr(0, length));
      INFO("cut to " << length << " bytes");
      CHECK_THROWS_AS(readMesh(dir / "cut.glb"), InputError);
    }
  }
}

TEST_CASE("a .glb declaring huge lengths in a tiny file is refused without allocating") {
  const auto dir = sdm::test::scratchDir("gltf-bad-huge");
  const std::string json = R"({"asset":{"version":"2.0"}})";
  SECTION("total length") {
    sdm::test::writeFile(dir / "huge.glb", "glTF" + u32(2) + u32(0xFFFFFFF0u) +
                                               u32(std::uint32_t(json.size())) + "JSON" + json);
    requireRefused(dir / "huge.glb", "truncated");
  }
  SECTION("JSON chunk length") {
    const std::string body = u32(0xFFFFFF00u) + "JSON" + json;
    sdm::test::writeFile(dir / "huge.glb", "glTF" + u32(2) + u32(std::uint32_t(12 + body.size())) + body);
    requireRefused(dir / "huge.glb", "JSON chunk");
  }
  SECTION("BIN chunk and buffer byteLength") {
    std::string text = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":4000000000}]})";
    while (text.size() % 4) text += ' ';
    const std::string body =
        u32(std::uint32_t(text.size())) + "JSON" + text + u32(0xFFFFFFF0u) + "BIN" + '\0' + "abcd";
    sdm::test::writeFile(dir / "huge.glb", "glTF" + u32(2) + u32(std::uint32_t(12 + body.size())) + body);
    requireRefused(dir / "huge.glb", "truncated");
  }
  SECTION("buffer byteLength beyond the BIN chunk") {
    AssetBuilder asset = octahedronAsset();
    const auto path = save(asset, dir, "liar", Packaging::Glb);
    std::string bytes = sdm::test::readFile(path);
    const std::string declared = "\"byteLength\":" + std::to_string(asset.bin.size()) + "}]";
    const auto at = bytes.rfind(declared);
    REQUIRE(at != std::string::npos);
    // Same length of text, so the container stays consistent: only the claim changes.
    std::string bigger = "\"byteLength\":" + std::string(std::to_string(asset.bin.size()).size(), '9') + "}]";
    bytes.replace(at, declared.size(), bigger);
    sdm::test::writeFile(path, bytes);
    requireRefused(path, "BIN chunk");
  }
  SECTION("accessor count far past its bufferView") {
    AssetBuilder asset = withJson([](Json& document) { document["accessors"][0]["count"] = 4000000000ull; });
    requireRefused(save(asset, dir, "count", Packaging::Glb), "runs past the end of bufferView");
  }
  SECTION("accessor without bufferView asking for billions of zeros") {
    AssetBuilder asset = withJson([](Json& document) {
      document["accessors"][0].erase("bufferView");
      document["accessors"][0]["count"] = 3000000000ull;
    });
    requireRefused(save(asset, dir, "zeros", Packaging::Glb), "values from accessors without a bufferView");
  }
}

TEST_CASE("one accessor drawn by thousands of nodes is refused before anything is read") {
  const auto dir = sdm::test::scratchDir("gltf-bad-amplified");
  AssetBuilder asset;
  const int position = asset.addFloats(std::vector<float>(3 * 100000, 0.5f), "VEC3", true);
  asset.json["meshes"] = Json::array({Json::object(
      {{"primitives", Json::array({Json::object({{"attributes", {{"POSITION", position}}}})})}})});
  for (int n = 0; n < 400; ++n) asset.addNode({{"mesh", 0}}, true);  // 40 million vertices
  requireRefused(save(asset, dir, "amplified", Packaging::Glb), "sdm does not load assets this large");
}

TEST_CASE("a missing external buffer file is named") {
  const auto dir = sdm::test::scratchDir("gltf-bad-missing-bin");
  const auto path = save(octahedronAsset(), dir, "mesh", Packaging::ExternalBin);
  std::filesystem::remove(dir / "mesh.bin");
  requireRefused(path, "buffer 0 'mesh.bin' not found");
  SECTION("even when the current folder has a file of that name") {
    const auto previous = std::filesystem::current_path();
    const auto other = sdm::test::scratchDir("gltf-bad-missing-bin-cwd");
    save(octahedronAsset(), other, "mesh", Packaging::ExternalBin);
    std::filesystem::current_path(other);
    try {
      requireRefused(path, "not found");
    } catch (...) {
      std::filesystem::current_path(previous);
      throw;
    }
    std::filesystem::current_path(previous);
  }
}

TEST_CASE("an external buffer of the wrong size is refused") {
  const auto dir = sdm::test::scratchDir("gltf-bad-short-bin");
  const auto path = save(octahedronAsset(), dir, "mesh", Packaging::ExternalBin);
  sdm::test::writeFile(dir / "mesh.bin", "tiny");
  requireRefused(path, "has 4 bytes but its byteLength says");
}

TEST_CASE("a glTF without triangle primitives is refused") {
  const auto dir = sdm::test::scratchDir("gltf-bad-no-triangles");
  SECTION("lines only") {
    AssetBuilder asset = withJson([](Json& document) { document["meshes"][0]["primitives"][0]["mode"] = 1; });
    requireRefused(save(asset, dir, "lines", Packaging::Glb), "no triangle primitive");
  }
  SECTION("no meshes at all") {
    AssetBuilder asset;
    asset.addNode({{"name", "empty"}}, true);
    requireRefused(save(asset, dir, "empty", Packaging::DataUri), "no triangle primitive");
  }
}

TEST_CASE("malformed JSON is refused") {
  const auto dir = sdm::test::scratchDir("gltf-bad-json");
  sdm::test::writeFile(dir / "broken.gltf", R"({"asset": {"version": "2.0"}, "nodes": [)");
  requireRefused(dir / "broken.gltf", "malformed JSON");
  sdm::test::writeFile(dir / "array.gltf", "[1, 2, 3]");
  requireRefused(dir / "array.gltf", "not a glTF file");
  sdm::test::writeFile(dir / "old.gltf", R"({"asset": {"version": "1.0"}})");
  requireRefused(dir / "old.gltf", "glTF version 1.0");
  sdm::test::writeFile(dir / "deep.gltf", R"({"asset": {"version": "2.0"}, "extras": )" +
                                              std::string(100000, '[') + std::string(100000, ']') + "}");
  requireRefused(dir / "deep.gltf", "nested deeper");
  sdm::test::writeFile(dir / "not.glb", "this is not binary glTF");
  requireRefused(dir / "not.glb", "not a GLB file");
}

TEST_CASE("accessors and indices out of bounds are refused") {
  const auto dir = sdm::test::scratchDir("gltf-bad-bounds");
  SECTION("accessor offset past its bufferView") {
    AssetBuilder asset = withJson([](Json& document) { document["accessors"][0]["byteOffset"] = 64; });
    requireRefused(save(asset, dir, "offset", Packaging::Glb), "runs past the end of bufferView");
  }
  SECTION("bufferView past its buffer") {
    AssetBuilder asset = withJson([](Json& document) { document["bufferViews"][0]["byteLength"] = 1 << 20; });
    requireRefused(save(asset, dir, "view", Packaging::DataUri), "runs past the end of buffer 0");
  }
  SECTION("accessor naming a missing bufferView") {
    AssetBuilder asset = withJson([](Json& document) { document["accessors"][0]["bufferView"] = 99; });
    requireRefused(save(asset, dir, "dangling", Packaging::Glb), "bufferView 99");
  }
  SECTION("index past the vertex count") {
    AssetBuilder asset = octahedronAsset();
    const int bad = asset.addIndices({0, 1, 200}, kUnsignedShort);
    asset.json["meshes"][0]["primitives"][0]["indices"] = bad;
    requireRefused(save(asset, dir, "index", Packaging::Glb), "mesh 0 primitive 0: index 2 is 200");
  }
  SECTION("attribute with fewer elements than POSITION") {
    AssetBuilder asset = octahedronAsset();
    asset.json["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] =
        asset.addFloats({0, 0, 1, 1}, "VEC2");
    requireRefused(save(asset, dir, "short", Packaging::Glb), "TEXCOORD_0 has 2 elements but POSITION has 6");
  }
  SECTION("byteStride smaller than the element") {
    AssetBuilder asset = withJson([](Json& document) { document["bufferViews"][0]["byteStride"] = 4; });
    requireRefused(save(asset, dir, "stride", Packaging::Glb), "byteStride");
  }
  SECTION("a malformed primitive (tinygltf would silently drop it)") {
    AssetBuilder asset = withJson([](Json& document) {
      document["meshes"][0]["primitives"].push_back(Json::object({{"attributes", {{"POSITION", "zero"}}}}));
    });
    requireRefused(save(asset, dir, "primitive", Packaging::Glb), "mesh 0 has a malformed primitive");
  }
  SECTION("a node cycle") {
    AssetBuilder asset =
        withJson([](Json& document) { document["nodes"][0]["children"] = Json::array({0}); });
    requireRefused(save(asset, dir, "cycle", Packaging::Glb), "reached twice");
  }
  SECTION("an image bufferView out of range") {
    AssetBuilder asset = withJson([](Json& document) {
      document["images"] = Json::array({Json::object({{"bufferView", 42}, {"mimeType", "image/png"}})});
    });
    CHECK_THROWS_AS(readMesh(save(asset, dir, "image", Packaging::Glb)), InputError);
  }
}

TEST_CASE("compressed meshes are refused clearly") {
  const auto dir = sdm::test::scratchDir("gltf-bad-draco");
  AssetBuilder asset = withJson([](Json& document) {
    document["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    document["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  });
  requireRefused(save(asset, dir, "draco", Packaging::Glb), "requires extension KHR_draco_mesh_compression");
  AssetBuilder meshopt =
      withJson([](Json& document) { document["extensionsRequired"] = {"EXT_meshopt_compression"}; });
  requireRefused(save(meshopt, dir, "meshopt", Packaging::Glb), "EXT_meshopt_compression");
}

TEST_CASE("corrupted files never crash the reader") {
  const auto dir = sdm::test::scratchDir("gltf-bad-fuzz");
  const Packaging packaging = GENERATE(Packaging::Glb, Packaging::DataUri);
  const std::string good = sdm::test::readFile(save(octahedronAsset(), dir, "good", packaging));
  const auto path = dir / (packaging == Packaging::Glb ? "fuzz.glb" : "fuzz.gltf");
  std::mt19937 random(packaging == Packaging::Glb ? 1u : 2u);
  int loaded = 0, refused = 0;
  for (int round = 0; round < 300; ++round) {
    std::string bytes = good;
    const int edits = 1 + int(random() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = random() % bytes.size();
      if (packaging == Packaging::DataUri && random() % 2 == 0) {
        bytes[at] = "0123456789-+.e,:[]{}\" "[random() % 22];  // JSON-shaped damage
      } else {
        bytes[at] = char(random());
      }
    }
    sdm::test::writeFile(path, bytes);
    try {
      const Mesh mesh = readMesh(path);
      for (const auto& t : mesh.triangles) REQUIRE(std::max({t.x, t.y, t.z}) < mesh.vertexCount());
      ++loaded;
    } catch (const InputError& error) {
      REQUIRE_THAT(std::string(error.what()), StartsWith(path.string() + ": "));
      ++refused;
    }
  }
  CHECK(loaded + refused == 300);
}

TEST_CASE("custom scalars past the limit stay in the document, however many share one accessor") {
  const auto dir = sdm::test::scratchDir("gltf-bad-scalar-sets");
  AssetBuilder asset = octahedronAsset();
  const int shared = asset.addFloats({0, 1, 2, 3, 4, 5}, "SCALAR");
  for (int i = 0; i < 100; ++i)
    asset.json["meshes"][0]["primitives"][0]["attributes"]["_S" + std::to_string(100 + i)] = shared;
  const auto path = save(asset, dir, "scalars", Packaging::Glb);
  const Mesh mesh = readMesh(path);
  REQUIRE(mesh.scalars.size() == 8);
  CHECK(mesh.scalars[0].name == "_S100");
  CHECK(mesh.scalars[0].values == std::vector<float>{0, 1, 2, 3, 4, 5});
  // Written back, the asset still has all 100.
  writeMesh(mesh, dir / "again.glb");
  const Json again = readDocumentJson(dir / "again.glb");
  std::size_t custom = 0;
  for (const auto& [name, accessor] : again["meshes"][0]["primitives"][0]["attributes"].items())
    custom += name.rfind("_S", 0) == 0;
  CHECK(custom == 100);
}

TEST_CASE("attribute sets of zeros over millions of vertices are refused before anything is read") {
  // Millions of vertices without a bufferView, each with 8 UV sets that share one accessor of
  // zeros: a file of a few hundred bytes. 14,034,059 vertices (fuzz_gltf's find) fit the
  // loaded-values budget (19 floats each, 1 GiB in all) and took ASan 11 s to load; 2^24 do not.
  const auto dir = sdm::test::scratchDir("gltf-bad-zero-sets");
  for (const std::size_t count : {std::size_t(14034059), std::size_t(1) << 24}) {
    AssetBuilder asset;
    asset.json["accessors"] = Json::array({Json::object({{"componentType", kFloat},
                                                         {"count", count},
                                                         {"type", "VEC3"},
                                                         {"min", {0, 0, 0}},
                                                         {"max", {0, 0, 0}}}),
                                           Json::object({{"componentType", kFloat}, {"count", count}, {"type", "VEC2"}})});
    Json attributes = {{"POSITION", 0}};
    for (int set = 0; set < 8; ++set) attributes["TEXCOORD_" + std::to_string(set)] = 1;
    asset.addMeshNode(Json::array({Json::object({{"attributes", attributes}})}));
    const auto path = save(asset, dir, "zeros-" + std::to_string(count), Packaging::Glb);
    CHECK(std::filesystem::file_size(path) < 1000);
    requireRefused(path, "more than 4194304 values from accessors without a bufferView");
  }
}

TEST_CASE("attribute sets over an instanced mesh count against the loaded-values budget") {
  // 1,000 real vertices with 8 UV sets, drawn by 20,000 nodes: 20 million vertices, under the
  // vertex limit, but 19 floats each, past the 2^28 floats the mesh may hold.
  const auto dir = sdm::test::scratchDir("gltf-bad-instanced-sets");
  AssetBuilder asset;
  const int position = asset.addFloats(std::vector<float>(3 * 1000, 0.5f), "VEC3", true);
  const int uv = asset.addFloats(std::vector<float>(2 * 1000, 0.25f), "VEC2");
  Json attributes = {{"POSITION", position}};
  for (int set = 0; set < 8; ++set) attributes["TEXCOORD_" + std::to_string(set)] = uv;
  asset.json["meshes"] = Json::array({Json::object({{"primitives", Json::array({Json::object({{"attributes", attributes}})})}})});
  for (int n = 0; n < 20000; ++n) asset.addNode({{"mesh", 0}}, true);
  requireRefused(save(asset, dir, "instanced", Packaging::Glb), "vertices with 19 attribute values each");
}
