#pragma once
// The quality ruler: how well a mesh (a fit's output) matches a target surface, and whether it is
// still a clean surface (orientation, self-intersections, distortion against its source).
// `sdm eval` prints it and the fitter's report embeds it; docs/metrics.md defines every figure.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <utility>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/tuning.h"
#include "eval/distance_stats.h"
#include "eval/distortion.h"
#include "surface/data_support.h"
#include "surface/target_surface.h"

namespace sdm {

struct QualityOptions {
  std::size_t samples = tuning::kQualitySamples;     // random points on each surface, besides its vertices
  std::uint64_t seed = 1;                            // the same seed gives the same figures
  double coverageFraction = tuning::kCoverageShare;  // of the target's diagonal: what counts as "covered"
  // How far a control point looks for its face in error D. 0: the fitter's reach, energyReach()
  // (fit/energy_minimization.h), so the figure matches the fit log. The paper's unbounded search
  // (the diagonal) is slow and lets points outside a vertex match faces across the shape; see
  // docs/metrics.md.
  double errorDMaxDistance = 0.0;
};

struct QualityReport {
  std::size_t faces = 0;
  std::size_t flippedFaces = 0;           // normal against the target's outward normal
  std::size_t selfIntersectingPairs = 0;  // face pairs sharing no vertex that meet
  std::size_t degenerateFaces = 0;        // no usable normal; neither flipped nor good
  DistanceStats outputToTarget, targetToOutput;  // absolute units
  double coverage = 0;          // fraction of target samples within coverageDistance of the output
  double coverageDistance = 0;  // coverageFraction * targetDiagonal
  double errorD = 0;            // the paper's eq. 3 against the target's control points
  double targetDiagonal = 0;
  std::optional<Distortion> distortion;        // when a source mesh was given
  // Against a prepared target's data (when evaluateQuality was given it): distances from the
  // output count only where data lies under it, coverage counts the data's samples, and faces are
  // judged against the data's normals there and against the proxy elsewhere.
  bool measuredAgainstData = false;
  std::size_t verticesWithoutData = 0;  // output vertices with no data under them
  std::vector<std::uint32_t> flippedFaceList;  // ascending, for renderers
  std::vector<std::pair<std::uint32_t, std::uint32_t>> selfIntersectingPairList;  // (f, g), f < g, ascending

  /// Every figure but the two lists; distances also as percent of targetDiagonal.
  nlohmann::json toJson() const;
};

/// Measures the mesh (positions, triangles) against `target`. With `sourcePositions` (one per
/// vertex, the same triangles), also the distortion from source to output. With `data` (a
/// prepared target's data; `target` is then its proxy), distances, coverage and orientation are
/// measured against the data where there is data (docs/metrics.md). Parallel; the result depends
/// only on the inputs and options.seed.
QualityReport evaluateQuality(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                              const TargetSurface& target, const QualityOptions& options = {},
                              std::span<const glm::vec3> sourcePositions = {}, const DataReference* data = nullptr);

/// |v - target.closest(v)| for every vertex (the fitter's "_ERROR" attribute).
std::vector<float> vertexDistances(std::span<const glm::vec3> positions, const TargetSurface& target);

}  // namespace sdm
