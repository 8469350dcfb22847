#include "fit/local_refinement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sdm {

LocalRefinement refinementForPass(int pass) {
  const int ringsCount = int(tuning::kRefineExtraRings.size());
  LocalRefinement local;
  local.rings = tuning::kRefineRings + tuning::kRefineExtraRings[std::size_t(pass % ringsCount)];
  local.shrink = tuning::kRefineShrink / double(1 + (pass / ringsCount) % 2);
  local.sweeps = tuning::kRefineSweeps * ((pass / (2 * ringsCount)) % 2 ? tuning::kRefineLongSweepsFactor : 1);
  return local;
}

std::vector<std::uint8_t> refineAround(const SphericalAtlas& atlas, const MeshTopology& topology,
                                       std::span<const glm::uvec3> triangles, ReferenceShapes reference,
                                       std::span<const std::uint32_t> badFaces, std::span<const std::uint8_t> fixed,
                                       const LocalRefinement& refinement, LiftedRelaxOptions relax, LiftedMesh& mesh,
                                       ProgressSink& progress) {
  const std::size_t n = mesh.sphere.size();
  // Rings from the bad faces' corners, breadth first.
  constexpr int kFar = std::numeric_limits<int>::max();
  std::vector<int> rings(n, kFar);
  std::vector<std::uint32_t> frontier;
  for (std::uint32_t f : badFaces)
    for (int k = 0; k < 3; ++k)
      if (rings[triangles[f][k]] != 0) rings[triangles[f][k]] = 0, frontier.push_back(triangles[f][k]);
  for (int d = 1; d <= refinement.rings && !frontier.empty(); ++d) {
    std::vector<std::uint32_t> next;
    for (std::uint32_t v : frontier)
      for (std::uint32_t u : topology.ring(v))
        if (rings[u] > d) rings[u] = d, next.push_back(u);
    frontier = std::move(next);
  }
  // The outermost ring holds still: the region's outline on the sphere is kept.
  std::vector<std::uint8_t> held(n, 0);
  for (std::size_t v = 0; v < n; ++v) held[v] = rings[v] >= refinement.rings || (!fixed.empty() && fixed[v]);
  // Faces shrink toward the bad ones; the region keeps its total (its outline is held), so the
  // faces near the outline grow to make room.
  std::vector<double> scale(triangles.size(), 0.0);
  double total = 0.0, scaled = 0.0;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const int d = std::min({rings[triangles[f].x], rings[triangles[f].y], rings[triangles[f].z]});
    if (d >= refinement.rings) continue;
    scale[f] = refinement.shrink + (1.0 - refinement.shrink) * double(d) / refinement.rings;
    total += reference.area[f];
    scaled += reference.area[f] * scale[f];
  }
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    if (scale[f] == 0.0) continue;
    const double s = scale[f] * total / scaled;
    reference.area[f] *= s;
    reference.inverse[f] /= std::sqrt(s);
  }
  relax.sweeps = refinement.sweeps;
  relax.lambda *= refinement.areaWeight;
  relax.pullSweeps = 0;
  relaxLifted(atlas, topology, triangles, reference, held, {}, {}, mesh, relax, progress);
  for (std::uint8_t& h : held) h = !h;
  return held;
}

}  // namespace sdm
