#include "io/gltf/gltf_io.h"

#include "io/gltf/gltf_fresh_writer.h"
#include "io/gltf/gltf_load.h"
#include "io/gltf/gltf_mesh_builder.h"
#include "io/gltf/gltf_source_writer.h"

namespace sdm {

Mesh readGltf(const std::filesystem::path& path) {
  return gltf::buildMesh(gltf::loadGltfDocument(path));
}

void writeGltf(const Mesh& mesh, std::ostream& out, bool binary) {
  // A mesh read from glTF goes back into its own document; one whose vertex or face count has
  // changed since (or that never was glTF) is written as a plain single-primitive asset, and so
  // is one with morph targets or extras of its own: the source's targets and node transforms
  // describe the shape it was read as, not the new one.
  const auto* source = dynamic_cast<const GltfDocument*>(mesh.source.get());
  const bool ownShapeData = !mesh.morphTargets.empty() || !mesh.extrasJson.empty();
  gltf::GltfOutput output = source != nullptr && !ownShapeData && gltf::meshMatchesSource(*source, mesh)
                                ? gltf::writeFromSource(*source, mesh)
                                : gltf::writeFreshGltf(mesh);
  gltf::emitGltf(std::move(output), binary, out);
}

}  // namespace sdm
