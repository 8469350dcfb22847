#pragma once
// Closed-form geometry of single triangles: closest points, normals, areas.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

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

}  // namespace sdm
