#include "surface/face_orientation.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>

#include "surface/face_on_target.h"

namespace sdm {
namespace {

enum class FaceState : std::uint8_t { Good, Flipped, Degenerate };

bool spansOpposingSheets(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const TargetSurface& data) {
  const glm::vec3 na = data.closest(a).normal, nb = data.closest(b).normal, nc = data.closest(c).normal;
  return glm::dot(na, nb) < 0.0f || glm::dot(nb, nc) < 0.0f || glm::dot(nc, na) < 0.0f;
}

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
    else if (states[f] == FaceState::Degenerate) result.degenerate.push_back(f);
  }
  return result;
}

FaceOrientation classifyFaceOrientation(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                        const TargetSurface& target, const DataSupport* support) {
  FaceOrientation orientation = classifyFaceOrientation(positions, triangles, target);
  if (!support) return orientation;
  const DataReference& reference = support->reference();
  if (reference.data.isPointCloud() || !reference.proxyOnData.empty()) return orientation;
  // Over data, a face is judged against the data's normal; elsewhere against the proxy's. A proxy
  // that holds the data (its data triangles labelled) has the data's own orientation there, with
  // normals that do not end at the data's borders: it judges everywhere. A point cloud's
  // orientation is its proxy's (its normals are turned to agree with it), and a face's nearest
  // sample may lie on another sheet of a thin part: a cloud is judged by its proxy. So is a face
  // whose corners lie over data sheets facing opposite ways: it spans a slit (a mouth, a crack
  // the proxy bridges), and no normal of it can agree with both.
  const FaceOrientation againstData = classifyFaceOrientation(positions, triangles, reference.data);
  std::vector<std::uint8_t> flippedOnProxy(triangles.size(), 0), flippedOnData(triangles.size(), 0);
  for (std::uint32_t f : orientation.flipped) flippedOnProxy[f] = 1;
  for (std::uint32_t f : againstData.flipped) flippedOnData[f] = 1;
  std::vector<std::uint8_t> flipped(triangles.size(), 0);
  tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t f) {
    const glm::uvec3 t = triangles[f];
    const glm::vec3 centroid = (positions[t.x] + positions[t.y] + positions[t.z]) / 3.0f;
    if (!support->over(centroid)) {
      flipped[f] = flippedOnProxy[f];
      return;
    }
    flipped[f] = flippedOnData[f];
    if (flipped[f] && spansOpposingSheets(positions[t.x], positions[t.y], positions[t.z], reference.data))
      flipped[f] = flippedOnProxy[f];
  });
  orientation.flipped.clear();
  for (std::uint32_t f = 0; f < triangles.size(); ++f)
    if (flipped[f]) orientation.flipped.push_back(f);
  return orientation;
}

}  // namespace sdm
