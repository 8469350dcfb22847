#pragma once
// Checks on the raw glTF JSON made before tinygltf sees it: tinygltf trusts offsets and lengths,
// reports missing files in its own words, and would decode data we cannot handle. Every failure
// is an InputError "label: what is wrong (where)".
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>

namespace sdm::gltf {

/// Parses the JSON text of a .gltf file or GLB JSON chunk: refuses malformed JSON, absurd
/// nesting, a root that is not an object and assets that are not glTF 2.x.
nlohmann::ordered_json parseGltfJson(std::string_view text, const std::string& label);

/// Refuses extensionsRequired entries that change how geometry is stored and that sdm cannot
/// decode (KHR_draco_mesh_compression, EXT_meshopt_compression, ...). Extensions that only
/// concern materials, textures or lights are fine: they are written back as they are.
void checkRequiredExtensions(const nlohmann::ordered_json& document, const std::string& label);

/// Checks that every buffer's data exists and has its declared byteLength (external files beside
/// the asset in `folder`, data URIs, the GLB BIN chunk of `binSize` bytes), and that every
/// bufferView lies inside its buffer.
void checkBuffers(const nlohmann::ordered_json& document, const std::filesystem::path& folder, bool isGlb,
                  std::size_t binSize, const std::string& label);

/// A URI with %XX escapes decoded, the way tinygltf decodes the URIs it opens.
std::string decodeUri(const std::string& uri);

}  // namespace sdm::gltf
