#pragma once
// Shapes with a known mean and known modes for the averaging tests: a small sphere, a smooth
// displacement field over it, rigid motions, and the morph targets read back from a written glTF.
#include <filesystem>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace sdm::test {

/// sdm primitive sphere --level 2: 162 vertices.
Mesh sphereL2();

/// A smooth field over the vertices that is no rigid motion of them.
std::vector<glm::vec3> bumpField(const std::vector<glm::vec3>& positions);

/// base + t * field, vertex by vertex.
std::vector<glm::vec3> displaced(const std::vector<glm::vec3>& base, const std::vector<glm::vec3>& field,
                                 float t);

/// Rotation by `degrees` about `axis` (unit or not).
glm::dmat3 rotation(glm::dvec3 axis, double degrees);

/// rotation * p + translation for every point.
std::vector<glm::vec3> moved(const std::vector<glm::vec3>& points, const glm::dmat3& rotation,
                             const glm::dvec3& translation);

/// The largest distance between corresponding points.
double maxDistance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b);

/// The first mesh's first primitive's POSITION morph targets and the mesh's extras, as written.
struct WrittenMorphTargets {
  std::vector<std::vector<glm::vec3>> displacements;
  nlohmann::json extras;
};
WrittenMorphTargets readMorphTargets(const std::filesystem::path& gltf);

/// A mesh at `path` with `positions` in place of `mesh`'s.
void writeWithPositions(Mesh mesh, const std::vector<glm::vec3>& positions,
                        const std::filesystem::path& path);

}  // namespace sdm::test
