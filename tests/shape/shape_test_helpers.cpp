#include "shape/shape_test_helpers.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "io/gltf/gltf_accessor.h"
#include "io/gltf/gltf_load.h"
#include "io/mesh_io.h"
#include "primitives/primitives.h"

namespace sdm::test {

Mesh sphereL2() {
  return makePrimitive(parsePrimitiveSpec("sphere:L2"));
}

std::vector<glm::vec3> bumpField(const std::vector<glm::vec3>& positions) {
  std::vector<glm::vec3> field;
  for (const glm::vec3& p : positions)
    field.push_back({0.3f * p.x * p.y, 0.2f * std::sin(3.0f * p.z), 0.25f * p.x * p.x});
  return field;
}

std::vector<glm::vec3> displaced(const std::vector<glm::vec3>& base, const std::vector<glm::vec3>& field,
                                 float t) {
  std::vector<glm::vec3> out(base.size());
  for (std::size_t v = 0; v < base.size(); ++v) out[v] = base[v] + t * field[v];
  return out;
}

glm::dmat3 rotation(glm::dvec3 axis, double degrees) {
  axis = glm::normalize(axis);
  const double a = degrees * 3.14159265358979323846 / 180.0, c = std::cos(a), s = std::sin(a), k = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  // Rodrigues' formula, column by column.
  return glm::dmat3(glm::dvec3(c + x * x * k, y * x * k + z * s, z * x * k - y * s),
                    glm::dvec3(x * y * k - z * s, c + y * y * k, z * y * k + x * s),
                    glm::dvec3(x * z * k + y * s, y * z * k - x * s, c + z * z * k));
}

std::vector<glm::vec3> moved(const std::vector<glm::vec3>& points, const glm::dmat3& r,
                             const glm::dvec3& translation) {
  std::vector<glm::vec3> out;
  for (const glm::vec3& p : points) out.push_back(glm::vec3(r * glm::dvec3(p) + translation));
  return out;
}

double maxDistance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  double worst = 0.0;
  for (std::size_t v = 0; v < a.size(); ++v) worst = std::max(worst, double(glm::distance(a[v], b[v])));
  return worst;
}

WrittenMorphTargets readMorphTargets(const std::filesystem::path& gltf) {
  const auto document = sdm::gltf::loadGltfDocument(gltf);
  const tinygltf::Model& model = document->model;
  WrittenMorphTargets written;
  const auto& primitive = model.meshes.at(0).primitives.at(0);
  for (const auto& target : primitive.targets) {
    const auto values = sdm::gltf::readFloatAccessor(model, target.at("POSITION"), "target", gltf.string());
    std::vector<glm::vec3> displacement(values.count);
    for (std::size_t v = 0; v < values.count; ++v)
      displacement[v] = {values.values[3 * v], values.values[3 * v + 1], values.values[3 * v + 2]};
    written.displacements.push_back(std::move(displacement));
  }
  const nlohmann::json json = nlohmann::json::parse(document->json.dump());
  written.extras = json["meshes"][0].value("extras", nlohmann::json::object());
  return written;
}

void writeWithPositions(Mesh mesh, const std::vector<glm::vec3>& positions,
                        const std::filesystem::path& path) {
  mesh.positions = positions;
  writeMesh(mesh, path);
}

}  // namespace sdm::test
