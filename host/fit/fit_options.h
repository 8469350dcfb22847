#pragma once
// Everything a user can set for a fit, with the paper's defaults (eq. 21) and the readings that
// work (the method notes part B), all from core/tuning.h. Unset values are resolved from the mesh sizes by
// resolveParameters() and recorded in the report as "the parameters actually used".
#include <glm/vec3.hpp>

#include "core/tuning.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sdm {

enum class FitMethod {
  Sdm,    // the paper's method plus a fold-free finish (default)
  Paper,  // the published algorithm with the readings that work
  Som,    // plain Kohonen: Euclidean winner, no labels, no restarts, no energy step
};

enum class DensityMode {
  Auto,       // feature for --method sdm on a mesh target, else uniform
  Uniform,    // control points drawn in proportion to the area they stand for
  Feature,    // uniform, but denser where the target is thinner than the faces (feature_size.h; sdm only)
  Curvature,  // eq. 19: P_u = C_u / Z + beta, times the area
};

/// What Auto stands for with this method and target.
DensityMode resolvedDensity(DensityMode asked, FitMethod method, bool pointCloudTarget);
const char* densityName(DensityMode mode);

/// Feature constraint: template vertex `vertex` must end on the target point.
struct FeaturePair {
  std::uint32_t vertex = 0;
  std::optional<std::uint32_t> targetVertex;  // a target vertex index, or
  glm::vec3 point{0.0f};                      // an explicit position (projected onto the target)
};

struct FitOptions {
  FitMethod method = FitMethod::Sdm;
  std::uint64_t seed = 1;
  std::size_t batch = 0;    // selections per batch; 0 = automatic; 1 = the paper's sequential order
  int threads = 0;          // 0 = all cores
  DensityMode density = DensityMode::Auto;
  double beta = tuning::kCurvatureBeta;        // eq. 19's floor on the selection probability (relative to the mean)
  std::size_t targetPoints = 0;  // control points; 0 = the target's vertices (or a primitive's default)
  std::vector<FeaturePair> features;

  // Learning (eqs. 9-12, 14, 21). Unset ones are resolved per mesh size.
  double epsStart = tuning::kEpsStart, epsEnd = tuning::kEpsEnd;
  std::optional<double> sigmaStart;  // rings; default kSigmaStartRings * sqrt(Nv / kSigmaReferenceVertices) (part B.3)
  double sigmaEnd = tuning::kSigmaEnd;
  double alpha = tuning::kAlpha;
  std::optional<double> eta0;        // selections per pass = eta0 * (number of control points)
  std::optional<int> eta1;           // restarts after foldovers (paper: 5-7)
  double restartFactor = tuning::kRestartFactor;      // eq. 14's h1..h4
  double zetaEdges = tuning::kZetaEdges;      // SD >= -zeta, zeta in mean target edges (part B.2)
  double tauSpacings = tuning::kTauSpacings;      // anchor when a control point is within tau (in mean spacings)

  // Energy minimization (eqs. 15, 18).
  double w = tuning::kEnergyW;
  double thetaE = tuning::kEnergyThetaE;      // stop when D / (mean target edge)^2 < thetaE
  int energySweeps = 0;              // 0 = automatic

  // sdm's fold-free finish (fold_free_finish.h).
  int finishSweeps = 0;      // 0 = automatic
  int finishPullSweeps = -1; // -1 = automatic
  double finishLambda = tuning::kRelaxLambda;
  double finishSphereEta = -1.0;  // selections of the learning on the sphere per vertex; -1 = automatic
  int finishCoverageRounds = tuning::kCoverageRepairRounds;  // passes of the coverage repair after the lift (0: none)
  int finishRefinePasses = tuning::kRefinePasses;  // local refinements around faces still bad after the repairs (0: none)
  int finishRetries = tuning::kFinishRetries;      // attempts again from a tilted turn while faces are left bad (0: none)
  bool finishSparseAtCrossings = false;  // few template vertices where the target crosses itself (sparseAtCrossings)

  bool verbose = false;
};

/// The resolved numbers a fit runs with.
struct FitParameters {
  double epsStart, epsEnd, sigmaStart, sigmaEnd, alpha;
  double eta0;
  int eta1;
  std::size_t selectionsPerPass;
  std::size_t batch;
  double zeta, tau;   // absolute lengths
  double w, thetaE;
  int energySweeps;
};

}  // namespace sdm
