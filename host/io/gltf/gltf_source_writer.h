#pragma once
// Writing a Mesh back into the glTF it was read from, losing nothing.
//
// Everything of the source is kept (nodes, materials, textures, skins, animations, morph targets,
// extras and extensions, vertex, face and corner order, every other attribute); each drawn
// primitive gets new POSITION (and NORMAL when the mesh has normals) accessors in its node's
// space, plus the mesh's scalars as float SCALAR attributes. All buffer data is gathered into one
// buffer and every image is embedded, so the output stands alone as .glb or as .gltf.
#include "io/gltf/gltf_document.h"
#include "io/gltf/gltf_write_common.h"
#include "mesh/mesh.h"

namespace sdm::gltf {

/// Whether `mesh` still has the vertex and face counts that the document's instances describe
/// (otherwise it cannot be written back into the document and is written on its own).
bool meshMatchesSource(const GltfDocument& source, const Mesh& mesh);

GltfOutput writeFromSource(const GltfDocument& source, const Mesh& mesh);

}  // namespace sdm::gltf
