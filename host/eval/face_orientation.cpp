#include "eval/face_orientation.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace sdm {
namespace {

enum class FaceState : std::uint8_t { Good, Flipped, Degenerate };

}  // namespace

FaceOrientation classifyFaceOrientation(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                        const TargetSurface& target) {
  std::vector<FaceState> states(triangles.size(), FaceState::Good);
  tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t f) {
    const glm::uvec3 t = triangles[f];
    const glm::dvec3 a(positions[t.x]), b(positions[t.y]), c(positions[t.z]);
    if (t.x == t.y || t.y == t.z || t.z == t.x || isDegenerateTriangle(a, b, c)) {
      states[f] = FaceState::Degenerate;
      return;
    }
    const TargetPoint closest = target.closest(glm::vec3((a + b + c) / 3.0));
    if (!(glm::dot(glm::cross(b - a, c - a), glm::dvec3(closest.normal)) > 0.0)) states[f] = FaceState::Flipped;
  });
  FaceOrientation result;
  for (std::uint32_t f = 0; f < states.size(); ++f) {
    if (states[f] == FaceState::Flipped) result.flipped.push_back(f);
    else if (states[f] == FaceState::Degenerate) ++result.degenerate;
  }
  return result;
}

}  // namespace sdm
