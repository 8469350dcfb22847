#pragma once
// Where a target crosses itself (a tail whose tube is pinched through itself, an arm pushed into
// the torso), a fit that lies on the target can hardly help crossing too. What the finish leaves
// bad is measured against those places, so that the report can say which of its faces are there.
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <span>

#include "surface/target_surface.h"

namespace sdm {

struct TargetCrossings {
  std::size_t pairs = 0;       // pairs of target faces that meet away from a shared vertex
  std::size_t facesThere = 0;  // of the faces asked about, those where the target crosses itself
};

/// The target's own crossing pairs (findSelfIntersections), and how many of `faces` (faces of the
/// mesh `positions`, `triangles`) lie where the target crosses itself: a crossing target face
/// comes within the face's longest edge of its centroid. A point cloud has no faces: {}.
TargetCrossings crossingsNear(const TargetSurface& target, std::span<const glm::vec3> positions,
                              std::span<const glm::uvec3> triangles, std::span<const std::uint32_t> faces);

}  // namespace sdm
