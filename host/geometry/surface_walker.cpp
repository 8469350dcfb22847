#include "geometry/surface_walker.h"

#include <cmath>

#include "geometry/triangle_geometry.h"

namespace sdm {

SurfaceWalker::SurfaceWalker(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                             const MeshTopology& topology)
    : positions_(positions), triangles_(triangles), topology_(topology) {}

SurfaceHit SurfaceWalker::project(const glm::vec3& query, std::uint32_t startFace, int maxSteps) const {
  auto closestOn = [&](std::uint32_t face) {
    const glm::uvec3 t = triangles_[face];
    return closestPointOnTriangle(query, positions_[t.x], positions_[t.y], positions_[t.z]);
  };
  std::uint32_t face = startFace;
  ClosestOnTriangle best = closestOn(face);
  bool settled = false;
  for (int step = 0; step < maxSteps && !settled; ++step) {
    const glm::uvec3 t = triangles_[face];
    const int zeros = (best.bary.x <= 0.0f) + (best.bary.y <= 0.0f) + (best.bary.z <= 0.0f);
    // Inside the face: a local minimum of the distance.
    if (zeros == 0) {
      settled = true;
      break;
    }
    std::uint32_t bestFace = face;
    if (zeros == 1) {
      // On an edge: only the face across it can be closer.
      const int opposite = best.bary.x <= 0.0f ? 0 : (best.bary.y <= 0.0f ? 1 : 2);
      const std::uint32_t across = topology_.faceAcross(face, (opposite + 1) % 3);
      const ClosestOnTriangle c = closestOn(across);
      if (c.distanceSquared < best.distanceSquared) best = c, bestFace = across;
    } else {
      // At a corner: any face around it may be closer.
      const int corner = best.bary.x > 0.0f ? 0 : (best.bary.y > 0.0f ? 1 : 2);
      for (std::uint32_t candidate : topology_.faces(t[corner])) {
        if (candidate == face) continue;
        const ClosestOnTriangle c = closestOn(candidate);
        if (c.distanceSquared < best.distanceSquared) best = c, bestFace = candidate;
      }
    }
    if (bestFace == face) settled = true;
    face = bestFace;
  }
  SurfaceHit hit;
  hit.face = face;
  hit.bary = best.bary;
  hit.point = best.point;
  hit.distance = std::sqrt(best.distanceSquared);
  hit.valid = settled;  // false: the walk ran out of steps, the caller should search globally
  return hit;
}

}  // namespace sdm
