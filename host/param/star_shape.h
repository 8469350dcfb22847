#pragma once
// Star-shaped surfaces: every face faces away from a centre, so projecting the surface radially
// onto a sphere around that centre is one-to-one (an icosphere, a convex primitive).
#include <span>

#include <glm/vec3.hpp>

namespace sdm {

/// Whether every face of the surface is positively oriented as seen from `centre`.
bool isStarShaped(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles, const glm::vec3& centre);

}  // namespace sdm
