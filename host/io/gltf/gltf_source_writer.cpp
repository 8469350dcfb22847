#include "io/gltf/gltf_source_writer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/matrix.hpp>
#include <map>
#include <set>
#include <stdexcept>

#include "core/errors.h"
#include "io/gltf/gltf_accessor.h"
#include "io/gltf/gltf_buffer_builder.h"
#include "io/gltf/gltf_prune.h"

namespace sdm::gltf {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kDraco = "KHR_draco_mesh_compression";

/// The image type from its first bytes; the validator checks mimeType against the data.
std::string sniffImageType(const std::vector<unsigned char>& bytes) {
  const auto startsWith = [&](std::initializer_list<unsigned char> magic, std::size_t at = 0) {
    return bytes.size() >= at + magic.size() &&
           std::equal(magic.begin(), magic.end(), bytes.begin() + long(at));
  };
  if (startsWith({0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A})) return "image/png";
  if (startsWith({0xFF, 0xD8, 0xFF})) return "image/jpeg";
  if (startsWith({'R', 'I', 'F', 'F'}) && startsWith({'W', 'E', 'B', 'P'}, 8)) return "image/webp";
  if (startsWith({0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, 0x0D, 0x0A, 0x1A, 0x0A})) return "image/ktx2";
  return "";
}

/// Copies every bufferView's bytes into the one output buffer, keeping bufferView indices.
void gatherBufferViews(const GltfDocument& source, Json& out, BufferBuilder& builder) {
  const auto views = out.find("bufferViews");
  if (views == out.end()) return;
  const auto& model = source.model;
  if (views->size() != model.bufferViews.size())
    throw std::logic_error("writeGltf: the source document's JSON and model disagree on bufferViews");
  for (std::size_t i = 0; i < model.bufferViews.size(); ++i) {
    const tinygltf::BufferView& view = model.bufferViews[i];
    const auto& data = model.buffers.at(std::size_t(view.buffer)).data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
      throw std::logic_error("writeGltf: bufferView " + std::to_string(i) + " lies outside its buffer");
    const std::size_t offset =
        builder.append(std::span<const std::uint8_t>(data.data() + view.byteOffset, view.byteLength));
    (*views)[i]["buffer"] = 0;
    (*views)[i]["byteOffset"] = offset;
  }
}

/// Images that were files or data URIs move into the buffer, so the output needs nothing beside it.
void embedImages(const GltfDocument& source, Json& out, BufferBuilder& builder) {
  const auto images = out.find("images");
  if (images == out.end()) return;
  for (std::size_t i = 0; i < images->size() && i < source.model.images.size(); ++i) {
    Json& image = (*images)[i];
    const tinygltf::Image& loaded = source.model.images[i];
    if (!image.contains("uri") || loaded.image.empty()) continue;  // in a bufferView already, or unreadable
    std::string mimeType = sniffImageType(loaded.image);
    if (mimeType.empty() && image.contains("mimeType") && image["mimeType"].is_string())
      mimeType = image["mimeType"].get<std::string>();
    if (mimeType.empty()) mimeType = loaded.mimeType;
    if (mimeType.empty()) continue;  // unknown type: a bufferView image needs one, so keep the uri
    image.erase("uri");
    image["bufferView"] = builder.addView(loaded.image, std::nullopt);
    image["mimeType"] = mimeType;
  }
}

/// The output mesh each drawn node uses. A glTF mesh drawn by several nodes (or also by nodes
/// outside the scene) gets a copy per further node, so that each copy can hold its own positions.
std::map<int, int> assignMeshes(const GltfDocument& source, Json& out) {
  std::set<int> drawingNodes;
  for (const auto& instance : source.instances) drawingNodes.insert(instance.node);
  std::set<int> usedElsewhere;
  const auto& nodes = source.model.nodes;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (nodes[n].mesh >= 0 && drawingNodes.count(int(n)) == 0) usedElsewhere.insert(nodes[n].mesh);
  }
  std::map<int, int> meshOfNode;
  std::set<int> claimed;
  for (const auto& instance : source.instances) {
    if (meshOfNode.count(instance.node) != 0) continue;
    if (usedElsewhere.count(instance.mesh) == 0 && claimed.insert(instance.mesh).second) {
      meshOfNode[instance.node] = instance.mesh;
      continue;
    }
    auto& meshes = out["meshes"];
    meshes.push_back(source.json.at("meshes").at(std::size_t(instance.mesh)));  // the untouched original
    const int copy = int(meshes.size() - 1);
    out["nodes"][std::size_t(instance.node)]["mesh"] = copy;
    meshOfNode[instance.node] = copy;
  }
  return meshOfNode;
}

/// Whether a scalar that came from the file can stay as the file had it on this primitive: the
/// primitive lacked it (the reader padded it with zeros; adding it would change the asset), or its
/// values are unchanged (the original accessor, maybe quantized, is kept).
bool keepsOriginalScalar(const GltfDocument& source, const GltfPrimitiveInstance& instance,
                         const ScalarAttribute& scalar, std::span<const float> values) {
  const auto& loaded = source.loadedScalars;
  if (std::find(loaded.begin(), loaded.end(), scalar.name) == loaded.end()) return false;
  const auto& attributes =
      source.model.meshes[std::size_t(instance.mesh)].primitives[std::size_t(instance.primitive)].attributes;
  const auto original = attributes.find(scalar.name);
  if (original == attributes.end()) return true;
  const AccessorValues before = readFloatAccessor(source.model, original->second, scalar.name, source.label);
  return before.values.size() == values.size() &&
         std::memcmp(before.values.data(), values.data(), values.size_bytes()) == 0;
}

/// Whether the file's accessor `index` holds `values` (count * components floats), as the reader
/// made them: a VEC3 colour stands for the mesh's RGBA with alpha 1.
bool holds(const GltfDocument& source, int index, std::span<const float> values, int components, const std::string& where) {
  const AccessorValues stored = readFloatAccessor(source.model, index, where, source.label);
  const std::size_t count = values.size() / std::size_t(components);
  if (stored.count != count) return false;
  for (std::size_t v = 0; v < count; ++v)
    for (int c = 0; c < components; ++c) {
      const float value = values[std::size_t(components) * v + std::size_t(c)];
      const float file = c < stored.components ? stored.values[std::size_t(stored.components) * v + std::size_t(c)] : 1.0f;
      if (std::memcmp(&value, &file, sizeof value) != 0) return false;
    }
  return true;
}

/// UV and colour sets the mesh changed get new float accessors; unchanged ones keep the file's own
/// (maybe quantized) data. A set the primitive lacked is added only when the mesh holds something
/// there other than the reader's padding (zeros for UVs, opaque white for colours).
template <class Vector>
void rewriteChangedSets(const GltfDocument& source, const GltfPrimitiveInstance& instance, Json& attributes,
                        const std::vector<std::vector<Vector>>& sets, const char* prefix, const Vector& padding,
                        BufferBuilder& builder) {
  constexpr int components = int(sizeof(Vector) / sizeof(float));
  const auto& original =
      source.model.meshes[std::size_t(instance.mesh)].primitives[std::size_t(instance.primitive)].attributes;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const std::string name = prefix + std::to_string(k);
    const std::span<const Vector> slice(sets[k].data() + instance.firstVertex, instance.vertexCount);
    const std::span<const float> values(&slice.front()[0], slice.size() * std::size_t(components));
    const auto it = original.find(name);
    const bool unchanged =
        it == original.end()
            ? std::all_of(slice.begin(), slice.end(), [&](const Vector& value) { return value == padding; })
            : holds(source, it->second, values, components, "mesh " + std::to_string(instance.mesh) + " " + name);
    if (!unchanged) attributes[name] = builder.addFloatAccessor(values, components, false);
  }
}

/// New POSITION / NORMAL / scalar accessors for one primitive instance, in its node's space, and
/// new UV and colour accessors where the mesh changed them.
/// Returns whether a Draco extension had to be dropped (its compressed data holds the old shape).
bool rewritePrimitive(const GltfDocument& source, const GltfPrimitiveInstance& instance, Json& primitive,
                      const Mesh& mesh, const std::vector<const ScalarAttribute*>& scalars,
                      BufferBuilder& builder) {
  const double det = glm::determinant(instance.world);
  if (!std::isfinite(det) || det == 0.0)
    throw InputError("cannot write glTF: node " + std::to_string(instance.node) +
                     "'s transform is not invertible, so its vertices cannot be put back in its space");
  const glm::dmat4 toLocal = glm::inverse(instance.world);
  const std::size_t first = instance.firstVertex;
  const std::size_t n = instance.vertexCount;

  std::vector<float> positions(3 * n);
  for (std::size_t v = 0; v < n; ++v) {
    const glm::dvec4 local = toLocal * glm::dvec4(glm::dvec3(mesh.positions[first + v]), 1.0);
    for (int c = 0; c < 3; ++c) {
      positions[3 * v + std::size_t(c)] = float(local[c]);
      if (!std::isfinite(positions[3 * v + std::size_t(c)]))
        throw InputError("cannot write glTF: vertex " + std::to_string(first + v) +
                         " overflows float in node " + std::to_string(instance.node) + "'s space");
    }
  }
  Json& attributes = primitive["attributes"];
  attributes["POSITION"] = builder.addFloatAccessor(positions, 3, true);

  if (!mesh.normals.empty()) {
    // World normals are inverse-transpose(world) * local normals; undoing that is transpose(world).
    const glm::dmat3 toLocalNormal = glm::transpose(glm::dmat3(instance.world));
    std::vector<float> normals(3 * n);
    for (std::size_t v = 0; v < n; ++v) {
      const glm::vec3 local = unitNormal(toLocalNormal * glm::dvec3(mesh.normals[first + v]));
      std::memcpy(&normals[3 * v], &local, sizeof local);
    }
    attributes["NORMAL"] = builder.addFloatAccessor(normals, 3, false);
  }
  for (const ScalarAttribute* scalar : scalars) {
    const std::span<const float> values(scalar->values.data() + first, n);
    if (keepsOriginalScalar(source, instance, *scalar, values)) continue;
    attributes[scalar->name] = builder.addFloatAccessor(values, 1, false);
  }
  if (n > 0) {
    rewriteChangedSets(source, instance, attributes, mesh.texcoords, "TEXCOORD_", glm::vec2(0.0f), builder);
    rewriteChangedSets(source, instance, attributes, mesh.colors, "COLOR_", glm::vec4(1.0f), builder);
  }

  const auto extensions = primitive.find("extensions");
  if (extensions == primitive.end() || !extensions->is_object() || !extensions->contains(kDraco))
    return false;
  extensions->erase(kDraco);
  if (extensions->empty()) primitive.erase("extensions");
  return true;
}

bool anyPrimitiveUses(const Json& out, const char* extension) {
  for (const auto& gltfMesh : out.value("meshes", Json::array())) {
    for (const auto& primitive : gltfMesh.value("primitives", Json::array())) {
      const auto extensions = primitive.find("extensions");
      if (extensions != primitive.end() && extensions->is_object() && extensions->contains(extension))
        return true;
    }
  }
  return false;
}

void removeFromList(Json& out, const char* list, const char* extension) {
  const auto it = out.find(list);
  if (it == out.end() || !it->is_array()) return;
  Json kept = Json::array();
  for (const auto& name : *it) {
    if (!(name.is_string() && name.get<std::string>() == extension)) kept.push_back(name);
  }
  if (kept.empty())
    out.erase(list);
  else
    *it = std::move(kept);
}

}  // namespace

bool meshMatchesSource(const GltfDocument& source, const Mesh& mesh) {
  if (source.instances.empty()) return false;
  const auto& last = source.instances.back();
  return std::size_t(last.firstVertex) + last.vertexCount == mesh.vertexCount() &&
         std::size_t(last.firstTriangle) + last.triangleCount == mesh.faceCount();
}

GltfOutput writeFromSource(const GltfDocument& source, const Mesh& mesh) {
  checkWritable(mesh);
  GltfOutput output;
  output.document = source.json;
  Json& out = output.document;
  // Create the arrays the builder appends to before any iterator into `out` is held: adding a key
  // to an ordered_json object may move its other members.
  if (!out.contains("bufferViews")) out["bufferViews"] = Json::array();
  if (!out.contains("accessors")) out["accessors"] = Json::array();
  BufferBuilder builder(out);
  gatherBufferViews(source, out, builder);
  embedImages(source, out, builder);

  const std::map<int, int> meshOfNode = assignMeshes(source, out);
  const auto scalars = distinctScalars(mesh);
  bool droppedDraco = false;
  for (const auto& instance : source.instances) {
    Json& primitive = out["meshes"][std::size_t(meshOfNode.at(instance.node))]["primitives"]
                         [std::size_t(instance.primitive)];
    droppedDraco |= rewritePrimitive(source, instance, primitive, mesh, scalars, builder);
  }
  if (droppedDraco && !anyPrimitiveUses(out, kDraco)) removeFromList(out, "extensionsUsed", kDraco);
  output.buffer = pruneUnusedData(out, std::move(builder.bytes()));
  return output;
}

}  // namespace sdm::gltf
