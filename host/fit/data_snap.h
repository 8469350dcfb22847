#pragma once
// The last stage of a fit onto a proxy that does not hold the data (an alpha wrap, a simplified
// copy): every vertex moves to the closest point of the data where that point is within reach and
// faces the same way as the proxy there, and moves back wherever moving turned or collapsed a face
// or made one that the report counts as bad.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "surface/target_surface.h"

namespace sdm {

struct SnapResult {
  std::size_t moved = 0;     // vertices now on the data
  std::size_t reverted = 0;  // moved back because a face of theirs turned or collapsed
  std::size_t rounds = 0;
  bool undone = false;       // the rounds did not settle, and every vertex went back
  std::size_t mended = 0;    // faces bad before the snap that moves onto the data made good
  double seconds = 0.0;
};

/// The faces of a mesh at these positions that the fit's report counts as bad (flipped,
/// degenerate or crossing another), ascending.
using BadFaces = std::function<std::vector<std::uint32_t>(std::span<const glm::vec3> positions)>;

/// `fixed` vertices (features) stay where they are; empty means none. A face that `badFaces` did
/// not count before the snap and counts after it has its moved vertices moved back, until no such
/// face is left: the snap never adds a bad face. Then the vertices of faces still bad try the data
/// whatever its normal, kept where that leaves fewer bad faces and no new one.
SnapResult snapOntoData(std::vector<glm::vec3>& positions, std::span<const glm::uvec3> triangles, const TargetSurface& proxy,
                        const TargetSurface& data, float reach, std::span<const std::uint8_t> fixed,
                        const BadFaces& badFaces);

}  // namespace sdm
