#include "surface/target_crossings.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <vector>

#include "geometry/self_intersection.h"
#include "geometry/triangle_geometry.h"

namespace sdm {

TargetCrossings crossingsNear(const TargetSurface& target, std::span<const glm::vec3> positions,
                              std::span<const glm::uvec3> triangles, std::span<const std::uint32_t> faces) {
  TargetCrossings out;
  if (target.isPointCloud()) return out;
  const TriangleScene& scene = target.scene();
  const std::vector<FacePair> pairs = findSelfIntersections(scene);
  out.pairs = pairs.size();
  if (pairs.empty()) return out;
  std::vector<std::uint8_t> crossing(scene.triangles().size(), 0);
  for (const auto& [f, g] : pairs) crossing[f] = crossing[g] = 1;
  const auto corners = scene.positions();
  for (std::uint32_t f : faces) {
    const glm::vec3 a = positions[triangles[f].x], b = positions[triangles[f].y], c = positions[triangles[f].z];
    const glm::vec3 centroid = (a + b + c) / 3.0f;
    const float reach = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    bool there = false;
    scene.forEachFaceNear(centroid, reach, [&](std::uint32_t g) {
      if (there || !crossing[g]) return;
      const glm::uvec3 t = scene.triangles()[g];
      there = closestPointOnTriangle(centroid, corners[t.x], corners[t.y], corners[t.z]).distanceSquared <= reach * reach;
    });
    out.facesThere += there;
  }
  return out;
}

}  // namespace sdm
