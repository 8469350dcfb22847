#pragma once
// Which faces of a fitted mesh face the wrong way: a face is flipped when its normal points into
// the target rather than out of it, judged at the target point closest to the face's centroid.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "fit/target_surface.h"

namespace sdm {

struct FaceOrientation {
  std::vector<std::uint32_t> flipped;  // ascending face indices
  std::size_t degenerate = 0;          // faces without a usable normal, never counted as flipped
};

/// True when the triangle repeats a vertex or is thinner than 1e-6 of its longest edge (the rule
/// of `sdm info`, mesh_report.cpp): its normal's direction is then not defined in float.
bool isDegenerateTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

/// Flipped: (b - a) x (c - a) . n <= 0, where n is the target's outward normal at
/// target.closest(centroid). Parallel over faces.
FaceOrientation classifyFaceOrientation(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                        const TargetSurface& target);

}  // namespace sdm
