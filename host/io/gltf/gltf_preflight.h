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

/// Checks that every buffer's data exists and has its declared byteLength (external files inside
/// the asset's `folder`, data URIs, the GLB BIN chunk of `binSize` bytes), and that every
/// bufferView lies inside its buffer. A uri that leads out of the folder is refused.
void checkBuffers(const nlohmann::ordered_json& document, const std::filesystem::path& folder, bool isGlb,
                  std::size_t binSize, const std::string& label);

/// Refuses every image whose uri names a file outside the asset's `folder` (see gltf_uri.h).
/// Whether an image file inside it exists is not checked: tinygltf keeps the uri of an image it
/// cannot read, and the writer gives it back.
void checkImageUris(const nlohmann::ordered_json& document, const std::filesystem::path& folder,
                    const std::string& label);

}  // namespace sdm::gltf
