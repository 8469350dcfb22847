#pragma once
// Small measurements shared by the primitive tests.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>
#include <string>

#include "mesh/mesh.h"
#include "primitives/primitives.h"

namespace sdm::test {

/// The smallest interior angle over all faces, in degrees.
inline double minTriangleAngleDegrees(const Mesh& mesh) {
  double smallest = 180.0;
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 p[3] = {mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]};
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      smallest = std::min(smallest, std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v)));
    }
  }
  return smallest * 180.0 / std::numbers::pi;
}

/// makePrimitive(parsePrimitiveSpec(spec)), made once per test run: the templates take a while
/// in a debug build and several tests look at the same one.
inline const Mesh& cachedPrimitive(const std::string& spec) {
  static std::map<std::string, Mesh> cache;
  auto it = cache.find(spec);
  if (it == cache.end()) it = cache.emplace(spec, makePrimitive(parsePrimitiveSpec(spec))).first;
  return it->second;
}

inline glm::dvec3 faceNormal(const Mesh& mesh, const glm::uvec3& t) {
  const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
  return glm::normalize(glm::cross(b - a, c - a));
}

}  // namespace sdm::test
