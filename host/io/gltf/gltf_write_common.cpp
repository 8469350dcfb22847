#include "io/gltf/gltf_write_common.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <stdexcept>

#include "core/errors.h"
#include "io/gltf/glb_container.h"
#include "io/gltf/gltf_buffer_builder.h"
#include "io/gltf/gltf_message.h"

namespace sdm::gltf {
namespace {

void requireLength(std::size_t actual, std::size_t expected, const std::string& what) {
  if (actual != expected)
    throw std::invalid_argument("writeGltf: " + what + " has " + std::to_string(actual) + " values for " +
                                std::to_string(expected) + " vertices");
}

std::string text(const glm::vec3& p) {
  return std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z);
}

}  // namespace

void checkWritable(const Mesh& mesh) {
  const std::size_t n = mesh.vertexCount();
  if (n == 0) throw InputError("cannot write glTF: the mesh has no vertices");
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw InputError("cannot write glTF: more than 2^32 vertices");
  if (!mesh.normals.empty()) requireLength(mesh.normals.size(), n, "normals");
  for (std::size_t s = 0; s < mesh.texcoords.size(); ++s)
    requireLength(mesh.texcoords[s].size(), n, "TEXCOORD_" + std::to_string(s));
  for (std::size_t s = 0; s < mesh.colors.size(); ++s)
    requireLength(mesh.colors[s].size(), n, "COLOR_" + std::to_string(s));
  for (const auto& scalar : mesh.scalars)
    requireLength(scalar.values.size(), n, "scalar '" + scalar.name + "'");
  for (const MorphTarget& target : mesh.morphTargets) {
    requireLength(target.positionDisplacements.size(), n, "morph target '" + target.name + "'");
    for (const glm::vec3& d : target.positionDisplacements)
      if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z))
        throw InputError("cannot write glTF: morph target " + printable(target.name) + " has a non-finite displacement");
  }
  if (!mesh.extrasJson.empty() && !nlohmann::ordered_json::accept(mesh.extrasJson))
    throw std::invalid_argument("writeGltf: the mesh's extras are not JSON");
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const glm::uvec3 tri = mesh.triangles[t];
    if (tri.x >= n || tri.y >= n || tri.z >= n)
      throw std::invalid_argument("writeGltf: triangle " + std::to_string(t) + " names a vertex past " +
                                  std::to_string(n));
  }
  for (std::size_t v = 0; v < n; ++v) {
    const glm::vec3 p = mesh.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError("cannot write glTF: vertex " + std::to_string(v) + " has a non-finite position (" +
                       text(p) + "), which glTF cannot store");
  }
  for (const auto& scalar : mesh.scalars) {
    // The spec: "Application-specific attribute semantics MUST start with an underscore".
    if (scalar.name.size() < 2 || scalar.name[0] != '_')
      throw InputError("cannot write glTF: scalar attribute '" + printable(scalar.name) +
                       "' needs a name starting with '_' (e.g. _ERROR)");
    for (std::size_t v = 0; v < n; ++v) {
      if (!std::isfinite(scalar.values[v]))
        throw InputError("cannot write glTF: scalar attribute " + printable(scalar.name) +
                         " is not finite at vertex " + std::to_string(v));
    }
  }
}

std::vector<const ScalarAttribute*> distinctScalars(const Mesh& mesh) {
  std::vector<const ScalarAttribute*> chosen;
  for (const auto& scalar : mesh.scalars) {
    auto it = std::find_if(chosen.begin(), chosen.end(),
                           [&](const ScalarAttribute* s) { return s->name == scalar.name; });
    if (it != chosen.end())
      *it = &scalar;
    else
      chosen.push_back(&scalar);
  }
  return chosen;
}

glm::vec3 unitNormal(const glm::dvec3& normal) {
  const double length = glm::length(normal);
  if (!(length > 0.0) || !std::isfinite(length)) return {0.0f, 0.0f, 1.0f};
  return glm::vec3(normal / length);
}

void emitGltf(GltfOutput output, bool binary, std::ostream& out) {
  auto& document = output.document;
  nlohmann::ordered_json buffer = {{"byteLength", output.buffer.size()}};
  if (!binary) buffer["uri"] = "data:application/octet-stream;base64," + base64Encode(output.buffer);
  document["buffers"] = nlohmann::ordered_json::array({std::move(buffer)});
  // Strings came from a parsed file or from sdm; 'replace' only guards against invalid UTF-8.
  const auto error = nlohmann::ordered_json::error_handler_t::replace;
  if (binary) {
    writeGlb(out, document.dump(-1, ' ', false, error), output.buffer);
  } else {
    out << document.dump(1, ' ', false, error) << '\n';
  }
}

}  // namespace sdm::gltf
