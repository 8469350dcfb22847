#pragma once
// The paper's error D (eq. 3) of a mesh against a target's control points, computed with the
// fitter's own functions (energy_minimization.h): with the fitter's reach, the same figure as
// its log.
#include <span>

#include <glm/vec3.hpp>

#include "surface/target_surface.h"

namespace sdm {

/// Each control point corresponds to the nearest face whose plane's perpendicular foot lies
/// inside it, within `maxDistance` (points with none are left out); D averages, per vertex, the mean squared
/// point-to-plane distance of the points of its faces, over 3 * (faces of the vertex), summed over
/// vertices. Meshes that are not closed and consistently oriented get the same formula on their
/// plain vertex-face incidence.
double paperErrorD(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                   const TargetSurface& target, float maxDistance);

}  // namespace sdm
