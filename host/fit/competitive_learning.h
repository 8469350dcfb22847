#pragma once
// The SDM's competitive learning (paper section 3.3, steps 2-7): draw control points, find each
// one's winner, move the winner and its topological neighbours (eq. 17), relabel the moved
// vertices. Selections are processed in batches against one snapshot (fit_backend.h states the
// rule); batch size 1 is the paper's sequential order.
#include <functional>
#include <span>
#include <vector>

#include "core/progress.h"
#include "core/random.h"
#include "fit/fit_backend.h"
#include "fit/fit_options.h"
#include "geometry/point_grid.h"
#include "surface/target_surface.h"

namespace sdm {

/// Eqs. 9 and 11: exponential decay from start to end over one pass (u = t / T in [0, 1]).
struct LearningSchedule {
  double epsStart, epsEnd, sigmaStart, sigmaEnd;
  double eps(double u) const { return epsStart * std::pow(epsEnd / epsStart, u); }
  double sigma(double u) const { return sigmaStart * std::pow(sigmaEnd / sigmaStart, u); }
};

enum class WinnerRule {
  SignedDistance,  // Euclidean-closest among vertices with SD >= -zeta (part B.1, B.2)
  Euclidean,       // plain Kohonen
};

/// What a learning pass needs that does not change during the fit.
struct LearningContext {
  const MeshTopology& topology;
  const TargetSurface& target;
  FitBackend& backend;
  const PointGrid& controlGrid;                  // control points, for labelling
  const WeightedSampler& sampler;                // over control points, then feature points
  std::span<const FeaturePair> features;         // feature k is selection index controlCount + k
  std::span<const glm::vec3> featurePoints;      // on the target
  std::span<const glm::vec3> featureNormals;
};

struct LearningConfig {
  WinnerRule winnerRule = WinnerRule::SignedDistance;
  bool labels = true;          // anchor/free labels and Psi; off for plain SOM
  std::size_t selections = 0;  // T
  std::size_t batch = 0;       // 0: adaptive (tuning::kAutoBatchMeshShare of the mesh touched per batch)
  float zeta = 0.0f, tau = 0.0f, alpha = float(tuning::kAlpha);
};

/// The mesh as the learning leaves it: positions, labels, and where each vertex last met the target.
struct LearningState {
  std::vector<glm::vec3> positions;
  std::vector<std::uint8_t> anchored;
  std::vector<std::uint32_t> hint;  // target face (see TargetSurface::project)
};

struct PassStatistics {
  std::size_t selections = 0, batches = 0, withoutWinner = 0, vertexMoves = 0, anchored = 0;
  double seconds = 0.0;
};

/// One pass of T selections over the schedule. Deterministic for a given Random state.
PassStatistics runLearningPass(const LearningContext& context, LearningState& state, const LearningSchedule& schedule,
                               const LearningConfig& config, Random& random, ProgressSink& progress);

/// Labels every vertex from scratch (anchor when a control point on its outer side is within tau).
void labelAll(const LearningContext& context, LearningState& state, float zeta, float tau);

}  // namespace sdm
