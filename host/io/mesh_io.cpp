#include "io/mesh_io.h"

#include <algorithm>
#include <cctype>

#include "core/errors.h"
#include "io/atomic_file.h"
#include "io/gltf/gltf_io.h"
#include "io/input/read_error.h"
#include "io/obj_io.h"
#include "io/off_io.h"
#include "io/ply_io.h"
#include "io/stl_io.h"

namespace sdm {
MeshFormat formatFromPath(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".gltf") return MeshFormat::Gltf;
  if (extension == ".glb") return MeshFormat::Glb;
  if (extension == ".obj") return MeshFormat::Obj;
  if (extension == ".ply") return MeshFormat::Ply;
  if (extension == ".off") return MeshFormat::Off;
  if (extension == ".stl") return MeshFormat::Stl;
  throw InputError(displayPath(path) + ": unknown mesh format " + sdm::quoted(extension) +
                   " (expected .gltf .glb .obj .ply .off or .stl)");
}

bool canWrite(MeshFormat format) { return format != MeshFormat::Stl; }

Mesh readMesh(const std::filesystem::path& path) {
  const MeshFormat format = formatFromPath(path);
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throwReadError(path, "no such file");
  if (std::filesystem::is_directory(path, error)) throwReadError(path, "is a folder, not a mesh file");
  if (std::filesystem::file_size(path, error) == 0) throwReadError(path, "empty file");
  switch (format) {
    case MeshFormat::Gltf:
    case MeshFormat::Glb: return readGltf(path);
    case MeshFormat::Obj: return readObj(path);
    case MeshFormat::Ply: return readPly(path);
    case MeshFormat::Off: return readOff(path);
    case MeshFormat::Stl: return readStl(path);
  }
  throwReadError(path, "unsupported format");
}

void writeMesh(const Mesh& mesh, const std::filesystem::path& path) {
  const MeshFormat format = formatFromPath(path);
  if (!canWrite(format))
    throw InputError(displayPath(path) +
                     ": sdm reads STL but does not write it; use .glb, .gltf, .obj, .ply or .off");
  AtomicOutputFile file(path);
  switch (format) {
    case MeshFormat::Gltf: writeGltf(mesh, file.stream(), false); break;
    case MeshFormat::Glb: writeGltf(mesh, file.stream(), true); break;
    case MeshFormat::Obj: writeObj(mesh, file.stream()); break;
    case MeshFormat::Ply: writePly(mesh, file.stream()); break;
    case MeshFormat::Off: writeOff(mesh, file.stream()); break;
    case MeshFormat::Stl: break;
  }
  file.commit();
}

}  // namespace sdm
