#pragma once
// Which way a face lies against the target: the one rule by which the finish repairs faces and
// `sdm eval` counts them, so that what the finish leaves fold-free is what the report calls so.
#include <glm/vec3.hpp>

#include <cstdint>
#include <span>

#include "surface/target_surface.h"

namespace sdm {

enum class FaceSide { Outward, Flipped, Degenerate };

struct FaceOnTarget {
  FaceSide side = FaceSide::Outward;
  glm::dvec3 areaVector{0.0};  // (b - a) x (c - a)
  TargetPoint closest;         // the target point closest to the centroid (unset when degenerate)
};

/// Degenerate: isDegenerateTriangle. Flipped: (b - a) x (c - a) . n <= 0, where n is the target's
/// outward normal at the point closest to the float centroid (a + b + c) / 3. Every caller
/// computes that centroid the same way, because near a crease of the target a rounding of it
/// can change which face is closest, and with it the normal. `cornerFaces`, when given, are target
/// faces the corners lie on: they bound the search (the result is the same).
FaceOnTarget faceOnTarget(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const TargetSurface& target,
                          std::span<const std::uint32_t> cornerFaces = {});

}  // namespace sdm
