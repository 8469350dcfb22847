#pragma once
// Reading and writing meshes by file extension.
//
// Readers throw InputError with "path: what is wrong (where)". Writers write to a temporary file
// beside the destination and rename it into place, so a failure never leaves a partial file.
#include <filesystem>
#include <optional>

#include "mesh/mesh.h"

namespace sdm {

/// Format implied by a path's extension (.gltf .glb .obj .ply .off .stl, any case).
/// Throws InputError for an unknown extension.
MeshFormat formatFromPath(const std::filesystem::path& path);

/// Whether sdm can write this format (STL is read-only).
bool canWrite(MeshFormat format);

/// Reads any supported mesh file. Throws InputError on a missing, empty, truncated or malformed file.
Mesh readMesh(const std::filesystem::path& path);

/// Writes `mesh` in the format of `path`'s extension. When `mesh.source` came from the same format
/// family (glTF and GLB are one family), the source document is written back with new positions,
/// normals and scalars, keeping everything else; otherwise the generic attributes are written.
void writeMesh(const Mesh& mesh, const std::filesystem::path& path);

}  // namespace sdm
