#pragma once
// Writing a Mesh that did not come from a glTF: one node, one mesh, one primitive.
#include "io/gltf/gltf_write_common.h"
#include "mesh/mesh.h"

namespace sdm::gltf {

/// POSITION (with min/max), NORMAL when present, every TEXCOORD_n and COLOR_n set, the scalars as
/// float SCALAR attributes, and unsigned short or int indices. A mesh without faces becomes a
/// point primitive. The default material is used. Morph targets become the primitive's POSITION
/// targets (with zero default weights and their names in the mesh's extras.targetNames, beside
/// the mesh's own extrasJson).
GltfOutput writeFreshGltf(const Mesh& mesh);

}  // namespace sdm::gltf
