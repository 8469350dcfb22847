#pragma once
// An Embree scene over one triangle mesh, built once and queried many times from any thread:
// closest points, the paper's "perpendicular foot inside the face" correspondence, rays, and
// faces near a point. Positions can be updated in place (refit) when the mesh moves. The answers
// do not depend on the order in which Embree's hierarchy (built per instruction set) visits the
// faces: ties go to the lowest face index, and rays are decided by a double-precision test.
#include <embree3/rtcore.h>

#include <glm/vec4.hpp>

#include <functional>
#include <span>
#include <vector>

#include "core/tuning.h"
#include "geometry/surface_hit.h"

namespace sdm {

class TriangleScene {
 public:
  TriangleScene(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles);
  ~TriangleScene();
  TriangleScene(const TriangleScene&) = delete;
  TriangleScene& operator=(const TriangleScene&) = delete;

  /// Moves the vertices (same count) and refits the hierarchy.
  void updatePositions(std::span<const glm::vec3> positions);

  /// The search radius that still finds a face known to lie `distance` away.
  static float radiusReaching(float distance) {
    return distance * tuning::kSearchBallSlack + std::numeric_limits<float>::min();
  }

  /// Closest point on the mesh within maxDistance (invalid hit if none); of faces equally close,
  /// the lowest index.
  SurfaceHit closestPoint(const glm::vec3& query,
                          float maxDistance = std::numeric_limits<float>::infinity()) const;

  /// Whether some face lies closer than `radius` to query: closestPoint(query, radius).valid, but
  /// the search stops at the first such face.
  bool anyCloserThan(const glm::vec3& query, float radius) const;

  /// closestPoint(query, maxDistance), except that the search stops at the first face found closer
  /// than `near`: a hit with distance < near is that face's, not necessarily the closest. One
  /// search in place of anyCloserThan(query, near) followed by closestPoint.
  SurfaceHit closestUnlessCloserThan(const glm::vec3& query, float near, float maxDistance) const;

  /// Among faces whose plane's perpendicular foot from `query` lies inside the face, the one with
  /// the smallest distance (eq. 3's corresponding face), within maxDistance.
  SurfaceHit nearestFootInside(const glm::vec3& query, float maxDistance) const;

  /// First hit of the ray origin + t * direction (direction need not be unit) with t in (tNear, tFar):
  /// of the faces about Embree's hit, the first by rayTriangleHit (edges included), ties to the
  /// lowest index, with that test's t and barycentrics.
  RayHit intersect(const glm::vec3& origin, const glm::vec3& direction, float tNear, float tFar) const;

  /// Calls visit(face) for every face whose bounding box may touch the ball (centre, radius).
  void forEachFaceNear(const glm::vec3& centre, float radius, const std::function<void(std::uint32_t)>& visit) const;

  std::span<const glm::vec3> positions() const { return {reinterpret_cast<const glm::vec3*>(vertices_.data()), vertexCount_}; }
  std::span<const glm::uvec3> triangles() const { return triangles_; }

 private:
  std::vector<float> vertices_;  // x y z per vertex, padded: Embree reads 16 bytes past the last
  std::size_t vertexCount_ = 0;
  std::vector<glm::uvec3> triangles_;
  // Per face, its unit normal (xyz) and its plane's offset along it (w): a face whose plane lies
  // beyond the search ball is passed over before its closest point is computed.
  std::vector<glm::vec4> planes_;
  float extent_ = 0.0f;  // largest coordinate magnitude, which scales the rounding of both measures
  void computePlanes();
  RTCScene scene_ = nullptr;
  RTCGeometry geometry_ = nullptr;
};

}  // namespace sdm
