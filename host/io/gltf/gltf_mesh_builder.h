#pragma once
// Turning a loaded glTF document into an sdm Mesh: every triangle primitive drawn by the scene,
// in world space, concatenated in node order. Records each primitive instance in the document.
#include <memory>

#include "io/gltf/gltf_document.h"
#include "mesh/mesh.h"

namespace sdm::gltf {

/// Fills document->instances and returns the mesh, whose source is the document.
/// Throws InputError when nothing is drawn as triangles or when an accessor is unusable.
Mesh buildMesh(const std::shared_ptr<GltfDocument>& document);

}  // namespace sdm::gltf
