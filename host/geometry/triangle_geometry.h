#pragma once
// Closed-form geometry of single triangles: closest points, normals, areas.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>

namespace sdm {

struct ClosestOnTriangle {
  glm::vec3 point{0.0f};
  glm::vec3 bary{1.0f, 0.0f, 0.0f};  // weights of a, b, c
  float distanceSquared = 0.0f;
};

/// The point of triangle abc closest to p (Ericson, Real-Time Collision Detection, 5.1.5),
/// with its barycentric coordinates. Exact for degenerate triangles too.
ClosestOnTriangle closestPointOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

/// Unnormalized normal: (b - a) x (c - a), twice the area in length.
inline glm::vec3 triangleAreaVector(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return glm::cross(b - a, c - a);
}

inline float triangleArea(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return 0.5f * glm::length(triangleAreaVector(a, b, c));
}

/// Unit normal, or (0, 0, 0) for a triangle without area.
inline glm::vec3 triangleNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 n = triangleAreaVector(a, b, c);
  const float length = glm::length(n);
  return length > 0.0f ? n / length : glm::vec3(0.0f);
}

/// True when the triangle repeats a vertex or is thinner than 1e-6 of its longest edge: its
/// normal's direction is then not defined in float. The one rule of `sdm info`, the fit's quality
/// figures and the target preparation. Written so that NaN comes out degenerate too.
inline bool isDegenerateTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const double twiceArea = glm::length(glm::cross(b - a, c - a));
  const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  return !(twiceArea > 1e-6 * longest * longest);
}

}  // namespace sdm
