#include "io/gltf/gltf_mesh_builder.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <optional>

#include "core/errors.h"
#include "io/gltf/gltf_accessor.h"
#include "io/gltf/gltf_message.h"
#include "io/gltf/gltf_scene.h"

namespace sdm::gltf {
namespace {

// Limits that keep a small hostile file from making sdm allocate gigabytes. Many primitives or
// nodes may share one accessor, and an accessor without a bufferView is zeros that take no bytes,
// so the vertex total is not bounded by the file size; and every attribute set spans all
// vertices. Sets beyond these limits stay in the document (and are written back) but are not
// loaded. Real assets use one or two sets of each kind.
constexpr std::size_t kMaxTotalVertices = std::size_t(1) << 25;   // 33.5 million
constexpr std::size_t kMaxTotalTriangles = std::size_t(1) << 26;  // 67 million
constexpr int kMaxAttributeSets = 8;                              // TEXCOORD_0..7, COLOR_0..7
constexpr std::size_t kMaxScalarAttributes = 8;                   // custom "_NAME" scalars loaded
// Floats the loaded attributes may hold in all (1 GiB): kMaxTotalVertices vertices with a
// position, a normal and one UV set.
constexpr std::size_t kMaxLoadedValues = std::size_t(1) << 28;
// Values (floats and indices) the scene may draw from accessors without a bufferView, over all
// draws (16 MiB): such an accessor is zeros, plus its sparse values, that take no bytes of the
// file, so a few hundred bytes could otherwise ask for the whole budget above.
constexpr std::size_t kMaxValuesWithoutData = std::size_t(1) << 22;

/// n for "PREFIX_n" (decimal, no sign, no leading zeros), or nothing.
std::optional<int> setIndex(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  const char* first = name.data() + prefix.size();
  const char* last = name.data() + name.size();
  if (*first == '0' && last - first > 1) return std::nullopt;
  int value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end != last || value < 0 || value >= kMaxAttributeSets) return std::nullopt;
  return value;
}

/// Area-weighted vertex normals of the given triangles, for a primitive that has no NORMAL while
/// others do (Mesh.normals is all or nothing). Isolated vertices get +z.
void fillMissingNormals(std::vector<glm::vec3>& normals, const std::vector<glm::vec3>& positions,
                        const std::vector<glm::uvec3>& triangles, const GltfPrimitiveInstance& instance) {
  std::vector<glm::dvec3> sums(instance.vertexCount, glm::dvec3(0.0));
  for (std::uint32_t t = instance.firstTriangle; t < instance.firstTriangle + instance.triangleCount; ++t) {
    const glm::uvec3 tri = triangles[t];
    const glm::dvec3 a(positions[tri.x]), b(positions[tri.y]), c(positions[tri.z]);
    const glm::dvec3 faceNormal = glm::cross(b - a, c - a);  // length = twice the area
    for (int k = 0; k < 3; ++k) sums[tri[k] - instance.firstVertex] += faceNormal;
  }
  for (std::uint32_t v = 0; v < instance.vertexCount; ++v) {
    const double length = glm::length(sums[v]);
    normals[instance.firstVertex + v] =
        length > 0.0 && std::isfinite(length) ? glm::vec3(sums[v] / length) : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

/// Triangles of a primitive in its own vertex numbering, from its indices and mode.
std::vector<glm::uvec3> triangulate(const std::vector<std::uint32_t>& indices, int mode) {
  std::vector<glm::uvec3> triangles;
  const std::size_t n = indices.size();
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    triangles.reserve(n / 3);
    for (std::size_t i = 0; i + 2 < n; i += 3)
      triangles.emplace_back(indices[i], indices[i + 1], indices[i + 2]);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    // Spec: triangle i is (v_i, v_{i+1+i%2}, v_{i+2-i%2}); repeated vertices only join strips.
    for (std::size_t i = 0; i + 2 < n; ++i) {
      const glm::uvec3 t(indices[i], indices[i + 1 + i % 2], indices[i + 2 - i % 2]);
      if (t.x != t.y && t.y != t.z && t.x != t.z) triangles.push_back(t);
    }
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    for (std::size_t i = 0; i + 2 < n; ++i)
      triangles.emplace_back(indices[i + 1], indices[i + 2], indices[0]);
  }
  return triangles;
}

/// Whether an attribute is an application-specific scalar that the mesh can carry ("_ERROR").
bool isCustomScalar(const tinygltf::Model& model, const std::string& name, int accessor) {
  return name.size() > 1 && name[0] == '_' && accessor >= 0 &&
         std::size_t(accessor) < model.accessors.size() &&
         model.accessors[std::size_t(accessor)].type == TINYGLTF_TYPE_SCALAR;
}

/// Which attribute sets the mesh gets, decided over all draws before anything is read: every set
/// spans every vertex (a primitive without it gets neutral values), so its cost is the scene's
/// vertex total.
struct AttributePlan {
  bool normals = false;
  std::size_t texcoordSets = 0, colorSets = 0;
  std::vector<std::string> scalars;  // the first kMaxScalarAttributes names, in draw order

  bool loadsScalar(const std::string& name) const {
    return std::find(scalars.begin(), scalars.end(), name) != scalars.end();
  }
  std::size_t valuesPerVertex() const {
    return 3 + (normals ? 3 : 0) + 2 * texcoordSets + 4 * colorSets + scalars.size();
  }

  /// Whether the mesh gets this attribute of a primitive (after add has seen every draw).
  bool loads(const tinygltf::Model& model, const std::string& name, int accessor) const {
    return name == "POSITION" || name == "NORMAL" || setIndex(name, "TEXCOORD_") || setIndex(name, "COLOR_") ||
           (isCustomScalar(model, name, accessor) && loadsScalar(name));
  }

  void add(const tinygltf::Model& model, const tinygltf::Primitive& primitive) {
    for (const auto& [name, accessor] : primitive.attributes) {
      if (name == "NORMAL") {
        normals = true;
      } else if (const auto set = setIndex(name, "TEXCOORD_")) {
        texcoordSets = std::max(texcoordSets, std::size_t(*set) + 1);
      } else if (const auto colorSet = setIndex(name, "COLOR_")) {
        colorSets = std::max(colorSets, std::size_t(*colorSet) + 1);
      } else if (isCustomScalar(model, name, accessor) && !loadsScalar(name) &&
                 scalars.size() < kMaxScalarAttributes) {
        scalars.push_back(name);
      }
    }
  }
};

bool isTriangleMode(int mode) {
  return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
         mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

class MeshAssembler {
 public:
  MeshAssembler(const tinygltf::Model& model, const AttributePlan& plan, const std::string& label)
      : model_(model), plan_(plan), label_(label) {}

  void add(int node, int meshIndex, int primitiveIndex, const glm::dmat4& world,
           std::vector<GltfPrimitiveInstance>& instances);
  Mesh finish(const std::vector<GltfPrimitiveInstance>& instances);
  const std::vector<std::string>& loadedScalars() const { return loadedScalars_; }

 private:
  AccessorValues attribute(int accessor, const std::string& where, std::size_t vertexCount,
                           std::initializer_list<int> components) const;
  void padSets(std::size_t total);

  const tinygltf::Model& model_;
  const AttributePlan& plan_;
  const std::string& label_;
  Mesh mesh_;
  std::vector<std::size_t> instancesWithoutNormals_;
  std::vector<std::string> loadedScalars_;
  bool anyNormals_ = false;
};

AccessorValues MeshAssembler::attribute(int accessor, const std::string& where, std::size_t vertexCount,
                                        std::initializer_list<int> components) const {
  AccessorValues values = readFloatAccessor(model_, accessor, where, label_);
  if (std::find(components.begin(), components.end(), values.components) == components.end())
    throw InputError(label_ + ": " + where + ": accessor " + std::to_string(accessor) + " has " +
                     std::to_string(values.components) +
                     " components per element, which this attribute cannot have");
  if (values.count != vertexCount)
    throw InputError(label_ + ": " + where + " has " + std::to_string(values.count) +
                     " elements but POSITION has " + std::to_string(vertexCount));
  return values;
}

void MeshAssembler::padSets(std::size_t total) {
  // Every Mesh attribute array covers every vertex; a primitive without a set gets neutral values.
  for (auto& set : mesh_.texcoords) set.resize(total, glm::vec2(0.0f));
  for (auto& set : mesh_.colors) set.resize(total, glm::vec4(1.0f));
  for (auto& scalar : mesh_.scalars) scalar.values.resize(total, 0.0f);
  mesh_.normals.resize(total, glm::vec3(0.0f));
}

void MeshAssembler::add(int node, int meshIndex, int primitiveIndex, const glm::dmat4& world,
                        std::vector<GltfPrimitiveInstance>& instances) {
  const tinygltf::Primitive& primitive =
      model_.meshes[std::size_t(meshIndex)].primitives[std::size_t(primitiveIndex)];
  const std::string where =
      "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(primitiveIndex);
  const AccessorValues positions =
      readFloatAccessor(model_, primitive.attributes.at("POSITION"), where + " POSITION", label_);
  if (positions.components != 3) throw InputError(label_ + ": " + where + ": POSITION is not VEC3");
  const std::size_t vertexCount = positions.count;
  const std::size_t first = mesh_.positions.size();
  if (vertexCount > kMaxTotalVertices - first)
    throw InputError(label_ + ": more than " + std::to_string(kMaxTotalVertices) +
                     " vertices drawn in total (at " + where + "); sdm does not load assets this large");

  // Connectivity first: an out-of-range index is reported before anything is appended.
  std::vector<std::uint32_t> indices;
  if (primitive.indices >= 0) {
    indices = readIndexAccessor(model_, primitive.indices, where + " indices", label_);
    for (std::size_t i = 0; i < indices.size(); ++i) {
      if (indices[i] >= vertexCount)
        throw InputError(label_ + ": " + where + ": index " + std::to_string(i) + " is " +
                         std::to_string(indices[i]) + ", but the primitive has " +
                         std::to_string(vertexCount) + " vertices");
    }
  } else {
    indices.resize(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) indices[i] = std::uint32_t(i);
  }
  std::vector<glm::uvec3> triangles = triangulate(indices, primitive.mode);
  indices = {};
  if (triangles.size() > kMaxTotalTriangles - mesh_.triangles.size())
    throw InputError(label_ + ": more than " + std::to_string(kMaxTotalTriangles) +
                     " triangles drawn in total (at " + where + "); sdm does not load assets this large");

  // A mirroring transform turns counter-clockwise into clockwise; swap two corners so faces stay
  // outward in world space. The file's own index order is untouched (the writer keeps it).
  const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
  for (glm::uvec3& t : triangles) {
    if (mirrored) std::swap(t.y, t.z);
    t += glm::uvec3(std::uint32_t(first));
  }

  GltfPrimitiveInstance instance;
  instance.node = node;
  instance.mesh = meshIndex;
  instance.primitive = primitiveIndex;
  instance.firstVertex = std::uint32_t(first);
  instance.vertexCount = std::uint32_t(vertexCount);
  instance.firstTriangle = std::uint32_t(mesh_.triangles.size());
  instance.triangleCount = std::uint32_t(triangles.size());
  instance.world = world;
  mesh_.triangles.insert(mesh_.triangles.end(), triangles.begin(), triangles.end());

  mesh_.positions.reserve(first + vertexCount);
  for (std::size_t v = 0; v < vertexCount; ++v) {
    const glm::dvec4 local(positions.values[3 * v], positions.values[3 * v + 1], positions.values[3 * v + 2],
                           1.0);
    mesh_.positions.emplace_back(glm::vec3(world * local));
  }

  bool hasNormals = false;
  for (const auto& [name, accessor] : primitive.attributes) {
    const std::string attributeWhere = where + " " + printable(name);
    if (name == "NORMAL") {
      const AccessorValues normals = attribute(accessor, attributeWhere, vertexCount, {3});
      const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
      mesh_.normals.resize(first);
      for (std::size_t v = 0; v < vertexCount; ++v) {
        const glm::dvec3 n = normalMatrix * glm::dvec3(normals.values[3 * v], normals.values[3 * v + 1],
                                                       normals.values[3 * v + 2]);
        const double length = glm::length(n);
        mesh_.normals.emplace_back(length > 0.0 ? glm::vec3(n / length) : glm::vec3(n));
      }
      hasNormals = true;
    } else if (const auto set = setIndex(name, "TEXCOORD_")) {
      const AccessorValues uv = attribute(accessor, attributeWhere, vertexCount, {2});
      if (mesh_.texcoords.size() <= std::size_t(*set)) mesh_.texcoords.resize(std::size_t(*set) + 1);
      auto& target = mesh_.texcoords[std::size_t(*set)];
      target.resize(first, glm::vec2(0.0f));
      for (std::size_t v = 0; v < vertexCount; ++v)
        target.emplace_back(uv.values[2 * v], uv.values[2 * v + 1]);
    } else if (const auto colorSet = setIndex(name, "COLOR_")) {
      const AccessorValues color = attribute(accessor, attributeWhere, vertexCount, {3, 4});
      if (mesh_.colors.size() <= std::size_t(*colorSet)) mesh_.colors.resize(std::size_t(*colorSet) + 1);
      auto& target = mesh_.colors[std::size_t(*colorSet)];
      target.resize(first, glm::vec4(1.0f));
      const std::size_t c = std::size_t(color.components);
      for (std::size_t v = 0; v < vertexCount; ++v) {
        const float* rgba = &color.values[c * v];
        target.emplace_back(rgba[0], rgba[1], rgba[2], c == 4 ? rgba[3] : 1.0f);
      }
    } else if (isCustomScalar(model_, name, accessor) && plan_.loadsScalar(name)) {
      // Application-specific scalars (sdm writes "_ERROR"): loaded so that they survive a
      // conversion to another format and show up in `sdm info`.
      const AccessorValues values = attribute(accessor, attributeWhere, vertexCount, {1});
      auto it = std::find_if(mesh_.scalars.begin(), mesh_.scalars.end(),
                             [&wanted = name](const ScalarAttribute& s) { return s.name == wanted; });
      if (it == mesh_.scalars.end()) {
        it = mesh_.scalars.insert(mesh_.scalars.end(), ScalarAttribute{name, {}});
        loadedScalars_.push_back(name);
      }
      it->values.resize(first, 0.0f);
      it->values.insert(it->values.end(), values.values.begin(), values.values.end());
    }
    // TANGENT, JOINTS_n, WEIGHTS_n, sets past the limits and other attributes stay in the
    // document only.
  }
  padSets(first + vertexCount);
  if (hasNormals)
    anyNormals_ = true;
  else
    instancesWithoutNormals_.push_back(instances.size());
  instances.push_back(instance);
}

Mesh MeshAssembler::finish(const std::vector<GltfPrimitiveInstance>& instances) {
  if (!anyNormals_) {
    mesh_.normals.clear();
  } else {
    for (std::size_t i : instancesWithoutNormals_)
      fillMissingNormals(mesh_.normals, mesh_.positions, mesh_.triangles, instances[i]);
  }
  return std::move(mesh_);
}

/// Refuses, before anything is read, a scene whose draws add up past the limits (one accessor
/// drawn by many nodes or primitives can multiply a small file), counting every attribute set
/// the plan loads over every vertex. Counts are bounded by the data behind each accessor; the
/// reader reports an accessor that claims more than its data.
template <class Draws>
void refuseOversizedScene(const tinygltf::Model& model, const Draws& draws, const AttributePlan& plan,
                          const std::string& label) {
  std::size_t vertices = 0, corners = 0, withoutData = 0;
  const auto countOf = [&](int accessor) { return boundedCount(model, accessor); };
  // The values an accessor without a bufferView would give (its count times its components).
  const auto zeros = [&](int accessor) -> std::size_t {
    if (accessor < 0 || std::size_t(accessor) >= model.accessors.size()) return 0;
    const tinygltf::Accessor& a = model.accessors[std::size_t(accessor)];
    if (a.bufferView >= 0) return 0;
    return countOf(accessor) * std::size_t(std::max(tinygltf::GetNumComponentsInType(std::uint32_t(a.type)), 1));
  };
  const std::size_t maxVertices = std::min(kMaxTotalVertices, kMaxLoadedValues / plan.valuesPerVertex());
  for (const auto& draw : draws) {
    const auto& primitive = model.meshes[std::size_t(draw.mesh)].primitives[std::size_t(draw.primitive)];
    withoutData += zeros(primitive.indices);
    for (const auto& [name, accessor] : primitive.attributes)
      if (plan.loads(model, name, accessor)) withoutData += zeros(accessor);
    if (withoutData > kMaxValuesWithoutData)
      throw InputError(label + ": the scene draws more than " + std::to_string(kMaxValuesWithoutData) +
                       " values from accessors without a bufferView (zeros that take no bytes of the file; at "
                       "node " + std::to_string(draw.node) + "); sdm does not load assets this large");
    const std::size_t count = countOf(primitive.attributes.at("POSITION"));
    vertices += std::min(count, kMaxTotalVertices + 1);
    corners +=
        std::min(primitive.indices >= 0 ? countOf(primitive.indices) : count, 3 * kMaxTotalTriangles + 3);
    if (vertices > maxVertices || corners > 3 * kMaxTotalTriangles)
      throw InputError(label + ": the scene draws more than " + std::to_string(maxVertices) +
                       " vertices with " + std::to_string(plan.valuesPerVertex()) +
                       " attribute values each, or " + std::to_string(kMaxTotalTriangles) +
                       " triangles (at node " + std::to_string(draw.node) +
                       "); sdm does not load assets this large");
  }
}

}  // namespace

Mesh buildMesh(const std::shared_ptr<GltfDocument>& document) {
  const tinygltf::Model& model = document->model;
  const std::string& label = document->label;

  struct Draw {
    int node, mesh, primitive;
    glm::dmat4 world;
  };
  std::vector<Draw> draws, pointDraws;  // point primitives are drawn only when no triangles are (a point cloud)
  std::size_t meshNodes = 0, otherModes = 0, withoutPositions = 0;
  for (const PlacedNode& placed : placeSceneNodes(model, label)) {
    const tinygltf::Node& node = model.nodes[std::size_t(placed.node)];
    if (node.mesh < 0) continue;
    if (std::size_t(node.mesh) >= model.meshes.size())
      throw InputError(label + ": node " + std::to_string(placed.node) + " names mesh " +
                       std::to_string(node.mesh) + ", but there are " + std::to_string(model.meshes.size()) +
                       " meshes");
    ++meshNodes;
    // The spec says a skinned mesh ignores its node's transform: its vertices are placed by the
    // joints, and in the bind pose they already are where they belong.
    const glm::dmat4 world = node.skin >= 0 ? glm::dmat4(1.0) : placed.world;
    const auto& primitives = model.meshes[std::size_t(node.mesh)].primitives;
    for (std::size_t p = 0; p < primitives.size(); ++p) {
      if (primitives[p].mode == TINYGLTF_MODE_POINTS && primitives[p].attributes.count("POSITION")) {
        pointDraws.push_back({placed.node, node.mesh, int(p), world});
      } else if (!isTriangleMode(primitives[p].mode)) {
        ++otherModes;
      } else if (primitives[p].attributes.count("POSITION") == 0) {
        ++withoutPositions;  // the spec says such a primitive is not drawn
      } else {
        draws.push_back({placed.node, node.mesh, int(p), world});
      }
    }
  }
  if (draws.empty()) draws = std::move(pointDraws);
  if (draws.empty()) {
    std::string why = "no node of the scene draws a mesh";
    if (meshNodes > 0)
      why = std::to_string(otherModes) + " point or line primitives, " + std::to_string(withoutPositions) +
            " without POSITION";
    throw InputError(label + ": no triangle primitive in the default scene (" + why + ")");
  }
  AttributePlan plan;
  for (const Draw& draw : draws)
    plan.add(model, model.meshes[std::size_t(draw.mesh)].primitives[std::size_t(draw.primitive)]);
  refuseOversizedScene(model, draws, plan, label);

  MeshAssembler assembler(model, plan, label);
  for (const Draw& draw : draws)
    assembler.add(draw.node, draw.mesh, draw.primitive, draw.world, document->instances);
  document->loadedScalars = assembler.loadedScalars();
  Mesh mesh = assembler.finish(document->instances);
  mesh.source = document;
  return mesh;
}

}  // namespace sdm::gltf
