#pragma once
// glTF test files built in code: JSON plus one binary buffer, saved as .gltf with a data URI,
// .gltf with an external .bin, or .glb.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "io/gltf/gltf_document.h"

namespace sdm::test::gltf {

using Json = nlohmann::ordered_json;

inline constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123,
                     kUnsignedInt = 5125, kFloat = 5126;

enum class Packaging { DataUri, ExternalBin, Glb };

/// A glTF document under construction. The JSON's single buffer is completed when saved.
struct AssetBuilder {
  Json json;
  std::vector<std::uint8_t> bin;

  AssetBuilder();

  /// Appends raw bytes (4-byte aligned) as a bufferView; returns its index.
  int addView(const void* data, std::size_t size, std::optional<int> target = std::nullopt,
              int byteStride = 0);
  template <class T>
  int addView(const std::vector<T>& values, std::optional<int> target = std::nullopt, int byteStride = 0) {
    return addView(values.data(), values.size() * sizeof(T), target, byteStride);
  }
  int addAccessor(int view, int componentType, std::size_t count, const std::string& type,
                  bool normalized = false, std::size_t byteOffset = 0);
  /// A float accessor in its own bufferView, with min/max (which POSITION requires). Vertex data
  /// gets the ARRAY_BUFFER target; animation and skin data must not have one.
  int addFloats(const std::vector<float>& values, const std::string& type, bool bounds = false,
                bool vertexData = true);
  int addIndices(const std::vector<std::uint32_t>& indices, int componentType);
  /// Adds mesh {primitives} drawn by a new root node of scene 0; returns the node index.
  int addMeshNode(const Json& primitives, Json node = Json::object());
  int addNode(Json node, bool root);
};

/// Writes the asset into `folder` as `stem`.gltf / .glb (and `stem`.bin for ExternalBin).
std::filesystem::path save(const AssetBuilder& asset, const std::filesystem::path& folder,
                           const std::string& stem, Packaging packaging);

/// The regular octahedron with vertices at +-1 on each axis: 6 vertices, 8 outward faces.
std::vector<glm::vec3> octahedronPositions();
std::vector<glm::uvec3> octahedronTriangles();
/// A UV set and vertex colours that a round trip must keep bit for bit.
std::vector<glm::vec2> octahedronUvs();
std::vector<glm::vec4> octahedronColors();

struct OctahedronOptions {
  int indexType = kUnsignedShort;  // kUnsignedByte, kUnsignedShort, kUnsignedInt, or 0 for none
  bool interleaved = false;        // POSITION and NORMAL in one bufferView with byteStride 32
  bool uvs = true;
  bool colors = true;
  bool quantized = false;      // KHR_mesh_quantization: normalized short positions, scaled by the node
  Json node = Json::object();  // extra node properties (translation, rotation, scale, matrix, ...)
};

/// An asset drawing the octahedron once, built as the options say.
AssetBuilder octahedronAsset(const OctahedronOptions& options = {});

/// Primitive JSON for the octahedron's data added to `asset` (indexed u16, with UVs), offset by `shift`.
Json octahedronPrimitive(AssetBuilder& asset, glm::vec3 shift = glm::vec3(0.0f));

/// A tiny valid 1x1 PNG.
std::vector<std::uint8_t> tinyPng();

/// The asset with "everything": material with a texture (a PNG file, or a data URI when the
/// packaging is DataUri), sampler, TANGENT,
/// JOINTS_0/WEIGHTS_0 with a skin, an animation, a morph target, node hierarchy, extras and an
/// extension (one unknown to the writer, EXT_sdm_test on a node, unless `unknownExtension` is
/// false). Saved in `folder` with its image beside it.
std::filesystem::path saveRichAsset(const std::filesystem::path& folder, const std::string& stem,
                                    Packaging packaging, bool unknownExtension = true);

/// Signed volume (positive when faces point outward).
double signedVolume(const Mesh& mesh);

/// The raw bytes of an accessor (tightly packed), for bit-exact comparisons.
std::vector<std::uint8_t> accessorBytes(const tinygltf::Model& model, int index);

/// Checks that each mesh's first primitive holds in `after` the very bytes it held in `before`:
/// its indices and every attribute but POSITION and NORMAL.
void checkKeptAttributes(const tinygltf::Model& before, const tinygltf::Model& after);

/// Reads the document a path holds (the JSON of a .gltf or of a .glb's JSON chunk).
Json readDocumentJson(const std::filesystem::path& path);

/// A mesh made in memory (no source): a UV sphere-like grid with `rings` x `segments` quads.
Mesh makeGridSphere(int rings, int segments);

}  // namespace sdm::test::gltf
