#pragma once
// Loading a .gltf or .glb file into a GltfDocument (tinygltf model + original JSON), refusing
// every malformed or unsupported input with an InputError before tinygltf could misbehave on it.
#include <filesystem>
#include <memory>

#include "io/gltf/gltf_document.h"

namespace sdm::gltf {

/// The document's `instances` are left empty; buildMesh fills them.
std::shared_ptr<GltfDocument> loadGltfDocument(const std::filesystem::path& path);

}  // namespace sdm::gltf
