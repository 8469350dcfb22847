#pragma once
// The last stage of a fit onto a proxy that does not hold the data (an alpha wrap, a simplified
// copy): every vertex moves to the closest point of the data where that point is within reach and
// faces the same way as the proxy there, and moves back wherever moving turned or collapsed a face.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "fit/target_surface.h"

namespace sdm {

struct SnapResult {
  std::size_t moved = 0;     // vertices now on the data
  std::size_t reverted = 0;  // moved back because a face of theirs turned or collapsed
  std::size_t rounds = 0;
  double seconds = 0.0;
};

/// `fixed` vertices (features) stay where they are; empty means none.
SnapResult snapOntoData(std::vector<glm::vec3>& positions, std::span<const glm::uvec3> triangles, const TargetSurface& proxy,
                        const TargetSurface& data, float reach, std::span<const std::uint8_t> fixed);

}  // namespace sdm
