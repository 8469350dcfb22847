#include "eval/face_orientation.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "fit/face_side.h"

namespace sdm {
namespace {

enum class FaceState : std::uint8_t { Good, Flipped, Degenerate };

}  // namespace

FaceOrientation classifyFaceOrientation(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                        const TargetSurface& target) {
  std::vector<FaceState> states(triangles.size(), FaceState::Good);
  tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t f) {
    const glm::uvec3 t = triangles[f];
    if (t.x == t.y || t.y == t.z || t.z == t.x) {
      states[f] = FaceState::Degenerate;
      return;
    }
    const FaceSide side = faceOnTarget(positions[t.x], positions[t.y], positions[t.z], target).side;
    states[f] = side == FaceSide::Degenerate ? FaceState::Degenerate
                : side == FaceSide::Flipped  ? FaceState::Flipped
                                             : FaceState::Good;
  });
  FaceOrientation result;
  for (std::uint32_t f = 0; f < states.size(); ++f) {
    if (states[f] == FaceState::Flipped) result.flipped.push_back(f);
    else if (states[f] == FaceState::Degenerate) ++result.degenerate;
  }
  return result;
}

}  // namespace sdm
