#pragma once
// Curvature of the target for curvature-driven vertex density (paper section 3.4, eq. 19).
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/mesh_topology.h"

namespace sdm {

/// Absolute mean curvature per vertex from the cotangent Laplacian (Meyer et al. 2003), with
/// mixed-area normalization, so values are 1/length and comparable across resolutions.
std::vector<float> absoluteMeanCurvature(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                         const MeshTopology& topology);

}  // namespace sdm
