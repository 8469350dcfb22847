#pragma once
// Local closest-point projection on a closed triangle mesh: start from the face a point was last
// on and walk to neighbouring faces while that brings the surface closer. A moving vertex knows
// where it was, so this replaces most global queries - and it keeps a vertex on the sheet it was
// on instead of jumping across a thin part (two legs, an ear) to another one.
#include <span>

#include "geometry/mesh_topology.h"
#include "geometry/surface_hit.h"

namespace sdm {

class SurfaceWalker {
 public:
  SurfaceWalker(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles, const MeshTopology& topology);

  /// Closest point reachable by descending from `startFace` (a local minimum of the distance over
  /// faces; the global one when the query moved little). At most maxSteps face changes.
  SurfaceHit project(const glm::vec3& query, std::uint32_t startFace, int maxSteps = 256) const;

 private:
  std::span<const glm::vec3> positions_;
  std::span<const glm::uvec3> triangles_;
  const MeshTopology& topology_;
};

}  // namespace sdm
