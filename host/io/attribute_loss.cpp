#include "io/attribute_loss.h"

#include <algorithm>

#include "io/gltf/gltf_document.h"

namespace sdm {
namespace {

bool isGltf(MeshFormat format) { return format == MeshFormat::Gltf || format == MeshFormat::Glb; }

// Attributes of a glTF source that the Mesh does not hold (tangents, skinning, custom ones not
// read as scalars): only a glTF writer, which writes the document back, keeps them.
void addGltfOnlyAttributes(const Mesh& mesh, std::vector<std::string>& names) {
  const auto* document = dynamic_cast<const GltfDocument*>(mesh.source.get());
  if (!document) return;
  auto held = [&](const std::string& name) {
    if (name == "POSITION" || name == "NORMAL") return true;
    if (name.rfind("TEXCOORD_", 0) == 0 || name.rfind("COLOR_", 0) == 0) return true;  // counted from the Mesh
    return std::find(document->loadedScalars.begin(), document->loadedScalars.end(), name) != document->loadedScalars.end();
  };
  for (const GltfPrimitiveInstance& instance : document->instances) {
    const auto& primitive = document->model.meshes[std::size_t(instance.mesh)].primitives[std::size_t(instance.primitive)];
    for (const auto& [name, accessor] : primitive.attributes)
      if (!held(name) && std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
}

}  // namespace

std::vector<std::string> attributesLeftOut(const Mesh& mesh, MeshFormat format) {
  std::vector<std::string> names;
  if (isGltf(format)) return names;
  for (std::size_t k = 1; k < mesh.texcoords.size(); ++k) names.push_back("TEXCOORD_" + std::to_string(k));
  for (std::size_t k = 1; k < mesh.colors.size(); ++k) names.push_back("COLOR_" + std::to_string(k));
  if (format != MeshFormat::Ply)
    for (const ScalarAttribute& scalar : mesh.scalars) names.push_back(scalar.name);
  if (!mesh.morphTargets.empty())
    names.push_back("morph targets (" + std::to_string(mesh.morphTargets.size()) + ")");
  addGltfOnlyAttributes(mesh, names);
  return names;
}

std::string attributesLeftOutLine(const Mesh& mesh, const std::string& outputName, MeshFormat format) {
  const std::vector<std::string> names = attributesLeftOut(mesh, format);
  if (names.empty()) return {};
  std::string line = outputName + " cannot carry ";
  for (std::size_t k = 0; k < names.size(); ++k) line += (k ? ", " : "") + names[k];
  return line + ": left out (.glb keeps them)";
}

}  // namespace sdm
