#pragma once
// The tuned numbers of the fit's fold-free finish (docs/fitting.md), each with its unit and the
// reason for its value. The target preparation's are in target/preparation_constants.h.
#include <cstddef>

namespace sdm::tuning {

// ---- Sphere maps ----

/// Radial projection is kept while it spreads area at most this unevenly (ratio of the 95th to
/// the 5th area-weighted percentile of sphere share / surface share): beyond it the relaxation
/// cannot move enough vertices onto the parts the projection shrinks (a cylinder's caps).
inline constexpr double kRadialAreaSpread = 2.0;
/// Area weight (lambda, dimensionless) of the target's sphere map: high enough that every part of
/// the target, thin ones too, gets its share of the sphere and so of the template's vertices; not
/// higher, because a map that keeps the ears' area of bunny00 to the last stretches the faces at
/// their rims and leaves a flipped face there in fits of sphere L5 (docs/results.md).
inline constexpr double kTargetMapLambda = 10.0;
/// Vertex moves (count) a sphere map's full-resolution sweeps may make in all: they bring the map
/// nearer its energy's minimum, and small meshes can afford many sweeps.
inline constexpr std::size_t kSphereMapSweepMoves = 1000000;
/// Fewest and most full-resolution sweeps of a sphere map (sweeps).
inline constexpr int kSphereMapMinSweeps = 20;
inline constexpr int kSphereMapMaxSweeps = 200;

// ---- Start, relaxation and features ----

/// Area weight (lambda, dimensionless) of the relaxation's distortion energy and of the
/// template's own sphere map: shape and size count alike.
inline constexpr double kRelaxLambda = 1.0;
/// Relaxation sweeps on the target (sweeps) after the start.
inline constexpr int kRelaxSweeps = 20;
/// Sweeps (count) between updates of the reference face sizes, which follow the faces as they
/// move over the target (the wanted density differs from place to place).
inline constexpr int kRelaxRoundSweeps = 5;
/// Width (rings) of the learning on the sphere's first neighbourhood, at most: the start is
/// already laid out globally.
inline constexpr double kSphereLearningSigma = 3.0;
/// Pull weight (times an ordinary vertex's) of a feature vertex toward its point: a consistent
/// set of features is then nearly met by the relaxation alone.
inline constexpr double kFeaturePullBoost = 50.0;
/// Factor (per round) by which the features' pull grows while some cannot yet be placed.
inline constexpr double kFeaturePullGrowth = 4.0;
/// Rounds (count) of placing features exactly and relaxing around them.
inline constexpr int kFeatureRounds = 20;

// ---- Repairs ----

/// Passes (count) of the flip repair over the vertices of faces still flipped or crossing; it
/// stops early once a pass moves nothing.
inline constexpr int kFlipRepairRounds = 40;
/// Passes (count) of the coverage repair over the vertices around parts of the target no face
/// comes near.
inline constexpr int kCoverageRepairRounds = 10;
/// Local refinements (count) tried around faces the flip repair leaves bad.
inline constexpr int kRefinePasses = 6;
/// Refinements in a row (count) that leave no fewer bad faces after which no more are tried.
inline constexpr int kRefineStalePasses = 3;
/// Rings (count) of the first refinement region; later passes cycle through +2 and +4 rings,
/// since which size mends a spot depends on how far its bad faces reach.
inline constexpr int kRefineRings = 3;
/// Area (share of the reference) of the refined faces on the first pass; every other pass halves
/// it again.
inline constexpr double kRefineShrink = 0.25;
/// Attempts again (count) from a tilted turn while faces are left flipped or crossing.
inline constexpr int kFinishRetries = 2;
/// Tilt (degrees) of a retry's turn: another start, still close to the learned correspondences.
inline constexpr double kRetryTiltDegrees = 8.0;

}  // namespace sdm::tuning
