// libFuzzer target for one mesh reader (SDM_FUZZ_FORMAT: obj, off, ply, stl or gltf): read the
// input as a file of that format, then write what was read back, through the document (the
// format's own writer) and without it (OBJ's generic writer). Bad input must end in an
// InputError; anything else (a crash, a sanitizer report, another exception, a leak, a hang or a
// huge allocation) is a finding.
#include <cstring>
#include <sstream>

#include "core/errors.h"
#include "fuzz_input.h"
#include "io/gltf/gltf_io.h"
#include "io/mesh_io.h"
#include "io/obj_io.h"
#include "io/off_io.h"
#include "io/ply_io.h"

namespace {

std::string extensionFor(const std::uint8_t* data, std::size_t size) {
  const std::string format = SDM_FUZZ_FORMAT;
  if (format != "gltf") return "." + format;
  // One target for both glTF containers: the GLB magic picks the binary one.
  return size >= 4 && std::memcmp(data, "glTF", 4) == 0 ? ".glb" : ".gltf";
}

void writeBack(const sdm::Mesh& mesh) {
  std::ostringstream own, generic;
  switch (sdm::formatFromPath(std::string("x.") + SDM_FUZZ_FORMAT)) {
    case sdm::MeshFormat::Obj: sdm::writeObj(mesh, own); break;
    case sdm::MeshFormat::Off: sdm::writeOff(mesh, own); break;
    case sdm::MeshFormat::Ply: sdm::writePly(mesh, own); break;
    case sdm::MeshFormat::Gltf:
    case sdm::MeshFormat::Glb:
      sdm::writeGltf(mesh, own, true);
      sdm::writeGltf(mesh, own, false);
      break;
    case sdm::MeshFormat::Stl: sdm::writePly(mesh, own); break;
  }
  sdm::Mesh plain = mesh;
  plain.source.reset();
  sdm::writeObj(plain, generic);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = sdm::fuzz::inputFile(data, size, extensionFor(data, size));
  try {
    writeBack(sdm::readMesh(path));
  } catch (const sdm::InputError&) {
    // Refused: what bad input must get.
  }
  return 0;
}
