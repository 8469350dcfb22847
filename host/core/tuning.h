#pragma once
// The tuned numbers of the fit's fold-free finish and of the snap onto a scan's data
// (docs/fitting.md), each with its unit and the reason for its value. The target preparation's
// are in target/preparation_constants.h, the learning's defaults in fit/fit_options.h and, per
// method, in fitter.cpp's MethodTraits.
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
/// their rims, and a template's faces lifted through them come out as slivers.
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
/// Width (rings) of the learning on the sphere's first neighbourhood when none is given.
inline constexpr double kSphereLearningSigma = 3.0;
/// Width (rings) of that neighbourhood at most, whatever the learning's own sigma: the start is
/// already laid out globally.
inline constexpr double kSphereLearningMaxSigma = 4.0;
/// Selections per template vertex of the learning on the sphere with curvature density: it is
/// what carries a non-uniform density onto the target (off with uniform density).
inline constexpr double kCurvatureSphereEta = 4.0;
/// Pull weight (times an ordinary vertex's) of a feature vertex toward its point: a consistent
/// set of features is then nearly met by the relaxation alone.
inline constexpr double kFeaturePullBoost = 50.0;
/// Factor (per round) by which the features' pull grows while some cannot yet be placed.
inline constexpr double kFeaturePullGrowth = 4.0;
/// Rounds (count) of placing features exactly and relaxing around them.
inline constexpr int kFeatureRounds = 20;

// ---- Repairs ----

/// A face's badness to the repairs counts it a little bad once its normal is within acos of this
/// (dimensionless cosine; about 84 degrees) of the target's, and at least 1 when flipped: faces
/// should not just pass the test but pass it with room.
inline constexpr double kBadnessMarginCosine = 0.1;
/// Thinness (twice the area over the longest edge squared) below which a sliver counts as a
/// little bad, so that no move turns a flipped face into a degenerate one.
inline constexpr double kSliverThinness = 1e-3;
/// Passes (count) of the flip repair over the vertices of faces still flipped or crossing; it
/// stops early once a pass moves nothing.
inline constexpr int kFlipRepairRounds = 40;
/// Passes (count) of the coverage repair over the vertices around parts of the target no face
/// comes near.
inline constexpr int kCoverageRepairRounds = 10;
/// Target samples (count) per template face that the coverage repair assigns, besides the
/// target's vertices.
inline constexpr double kCoverageSamplesPerFace = 4.0;
/// Share of the target's diagonal beyond which a sample counts as uncovered: a little under the
/// 1 % that coverage is measured at, so that the repair closes gaps before they count.
inline constexpr double kCoverageReachShare = 0.007;
/// Share of the diagonal beyond which a face standing off the target counts too.
inline constexpr double kCoverageFaceReachShare = 0.002;
/// Share of the diagonal up to which the coverage repair counts a distance (a face farther off is
/// as bad as one this far: the search stays local).
inline constexpr double kCoverageDistanceCapShare = 0.05;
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
/// Relaxation sweeps (count) of a local refinement's region.
inline constexpr int kRefineSweeps = 10;
/// Area weight of a local refinement's relaxation, times the finish's own: size counts more than
/// shape there.
inline constexpr double kRefineAreaWeight = 4.0;
/// Attempts again (count) from a tilted turn while faces are left flipped or crossing.
inline constexpr int kFinishRetries = 2;
/// Tilt (degrees) of a retry's turn: another start, still close to the learned correspondences.
inline constexpr double kRetryTiltDegrees = 8.0;

// ---- Snap onto a scan's data (a proxy that does not hold it) ----

/// Cosine (dimensionless; 60 degrees) within which the data's normal must agree with the proxy's
/// for a vertex to move onto it: a wrap passes near data that faces elsewhere (the far wall of a
/// crack, a piece inside).
inline constexpr float kSnapMinNormalCosine = 0.5f;
/// Rounds (count) of moving back the vertices of turned or bad faces: each settles the faces
/// around the last one's, and a face whose vertices are all back cannot stay turned.
inline constexpr std::size_t kSnapMaxRounds = 16;
/// Faces (count) still bad after the snap whose vertices try the data anyway: each try evaluates
/// the whole mesh once, and a fit that leaves more has a problem no vertex move mends.
inline constexpr std::size_t kSnapMaxMendedFaces = 32;

}  // namespace sdm::tuning
