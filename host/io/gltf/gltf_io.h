#pragma once
// glTF 2.0 reading (.gltf with external or data-URI buffers, .glb) and writing, with tinygltf.
// See mesh_io.h for the contract every format follows.
#include <filesystem>
#include <ostream>

#include "mesh/mesh.h"

namespace sdm {

/// Every triangle primitive (strips and fans triangulated) of every mesh node in the default scene
/// (scene 0 when none is named; every parentless node when the file has no scenes), node
/// transforms applied, concatenated in node order (depth first). KHR_mesh_quantization and sparse
/// accessors are decoded; compressed meshes are refused. The mesh's source is a GltfDocument
/// (gltf_document.h) from which writeGltf can give the asset back whole.
/// Throws InputError "path: what is wrong (where)".
Mesh readGltf(const std::filesystem::path& path);

/// Writes .glb (binary = true) or a self-contained .gltf (one buffer as a data URI, images in it).
/// A mesh read from glTF is written back into its source document: only POSITION, NORMAL (when
/// the mesh has normals) and the mesh's scalars change. Other meshes become one node, one mesh,
/// one primitive. Throws InputError for what glTF cannot store (NaN positions, scalar names
/// without a leading '_').
void writeGltf(const Mesh& mesh, std::ostream& out, bool binary);

}  // namespace sdm
