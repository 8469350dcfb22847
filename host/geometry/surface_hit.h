#pragma once
// Typed results of surface queries, with explicit validity (geometry-central's SurfacePoint).
#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>

namespace sdm {

/// A point on a triangle mesh: face, barycentric coordinates and position.
struct SurfaceHit {
  std::uint32_t face = 0;
  glm::vec3 bary{1.0f, 0.0f, 0.0f};
  glm::vec3 point{0.0f};
  float distance = std::numeric_limits<float>::infinity();  // from the query point
  bool valid = false;
};

/// A ray's first hit: distance along the (unit) direction, face and barycentric coordinates.
struct RayHit {
  std::uint32_t face = 0;
  float t = std::numeric_limits<float>::infinity();
  glm::vec3 bary{1.0f, 0.0f, 0.0f};
  bool valid = false;
};

}  // namespace sdm
