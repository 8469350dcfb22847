#pragma once
// Area-uniform random points on a triangle mesh, the same for the same seed on every platform.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace sdm {

/// `count` points distributed uniformly by area over the mesh: a face by roulette wheel on the
/// face areas, then a uniform point inside it (the square-root warp). Deterministic in `seed`.
/// Empty when the mesh has no area.
std::vector<glm::vec3> sampleSurface(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                     std::size_t count, std::uint64_t seed);

}  // namespace sdm
