#include "io/gltf/gltf_fresh_writer.h"

#include "io/gltf/gltf_buffer_builder.h"

namespace sdm::gltf {
namespace {

template <class Vec>
std::span<const float> flat(const std::vector<Vec>& vectors) {
  return {reinterpret_cast<const float*>(vectors.data()), vectors.size() * Vec::length()};
}

}  // namespace

GltfOutput writeFreshGltf(const Mesh& mesh) {
  checkWritable(mesh);
  GltfOutput output;
  auto& document = output.document;
  document["asset"] = {{"version", "2.0"}, {"generator", "sdm"}};
  document["scene"] = 0;
  using Json = nlohmann::ordered_json;
  document["scenes"] = Json::array({Json::object({{"nodes", Json::array({0})}})});
  document["nodes"] = Json::array({Json::object({{"mesh", 0}})});
  BufferBuilder builder(document);

  Json attributes = Json::object();
  attributes["POSITION"] = builder.addFloatAccessor(flat(mesh.positions), 3, true);
  if (!mesh.normals.empty()) {
    std::vector<glm::vec3> normals;
    normals.reserve(mesh.normals.size());
    for (const glm::vec3& n : mesh.normals) normals.push_back(unitNormal(n));
    attributes["NORMAL"] = builder.addFloatAccessor(flat(normals), 3, false);
  }
  for (std::size_t s = 0; s < mesh.texcoords.size(); ++s)
    attributes["TEXCOORD_" + std::to_string(s)] = builder.addFloatAccessor(flat(mesh.texcoords[s]), 2, false);
  for (std::size_t s = 0; s < mesh.colors.size(); ++s)
    attributes["COLOR_" + std::to_string(s)] = builder.addFloatAccessor(flat(mesh.colors[s]), 4, false);
  for (const ScalarAttribute* scalar : distinctScalars(mesh))
    attributes[scalar->name] = builder.addFloatAccessor(scalar->values, 1, false);

  Json primitive = Json::object({{"attributes", std::move(attributes)}});
  Json targets = Json::array();
  for (const MorphTarget& target : mesh.morphTargets)
    targets.push_back(Json::object({{"POSITION", builder.addFloatAccessor(flat(target.positionDisplacements), 3, true)}}));
  if (!targets.empty()) primitive["targets"] = std::move(targets);
  if (mesh.triangles.empty()) {
    primitive["mode"] = 0;  // POINTS: glTF has no way to say "vertices, no faces" as triangles
  } else {
    const std::span<const std::uint32_t> indices(
        reinterpret_cast<const std::uint32_t*>(mesh.triangles.data()), mesh.triangles.size() * 3);
    primitive["indices"] = builder.addIndexAccessor(indices, std::uint32_t(mesh.vertexCount()));
    primitive["mode"] = 4;
  }
  Json gltfMesh = Json::object({{"primitives", Json::array({std::move(primitive)})}});
  if (!mesh.morphTargets.empty()) gltfMesh["weights"] = std::vector<float>(mesh.morphTargets.size(), 0.0f);
  Json extras = mesh.extrasJson.empty() ? Json::object() : Json::parse(mesh.extrasJson);
  if (!mesh.morphTargets.empty()) {
    // Blender (and three.js) name shape keys after the mesh's extras.targetNames.
    Json names = Json::array();
    for (const MorphTarget& target : mesh.morphTargets) names.push_back(target.name);
    extras["targetNames"] = std::move(names);
  }
  if (!extras.empty()) gltfMesh["extras"] = std::move(extras);
  document["meshes"] = Json::array({std::move(gltfMesh)});
  output.buffer = std::move(builder.bytes());
  return output;
}

}  // namespace sdm::gltf
