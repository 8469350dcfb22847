#pragma once
// Every tuned number of sdm, each with its unit and the reason for its value: the learning's
// defaults, the fold-free finish and the snap onto a scan's data (docs/fitting.md), and the
// target preparation (docs/targets.md).
#include <array>
#include <cstddef>
#include <cstdint>

namespace sdm::tuning {

// ---- Measuring a fit (eval/, `sdm eval`, every report's quality) ----

/// Random points (count) on each surface, besides its vertices, for the distance figures: enough
/// that the samples' seed moves them less than the quality targets' steps (`sdm eval` of a
/// sphere:L4 -> bull fit, --seed 1-4: p95 0.270-0.280 %, coverage 99.20-99.25 %).
inline constexpr std::size_t kQualitySamples = 100000;
/// Covered means within this share of the target's diagonal (docs/metrics.md): the distance at
/// which the fit's coverage target (>= 99.5 %) is stated.
inline constexpr double kCoverageShare = 0.01;

// ---- Learning (the paper's eq. 21 and the method notes' part B) ----

/// Learning rate at the start and the end of a pass (dimensionless, eq. 10): the paper's values.
inline constexpr double kEpsStart = 0.5;
inline constexpr double kEpsEnd = 0.05;
/// Neighbourhood width at the start (rings) for a template of kSigmaReferenceVertices vertices,
/// grown with sqrt(vertices / kSigmaReferenceVertices) (part B.3): sigma counts rings, and a finer
/// mesh needs more rings to move the same area.
inline constexpr double kSigmaStartRings = 3.0;
inline constexpr double kSigmaReferenceVertices = 2562.0;
/// Neighbourhood width at the end (rings, eq. 11): the paper's value, the winner alone.
inline constexpr double kSigmaEnd = 0.1;
/// Weight of Psi in the winner rule (dimensionless, eq. 12): the paper's value.
inline constexpr double kAlpha = 0.3;
/// Factor (dimensionless) by which a restart after a foldover scales the schedule (eq. 14, h1..h4).
inline constexpr double kRestartFactor = 0.1;
/// SD >= -zeta (mean target edges, part B.2): a vertex up to one edge inside may still win.
inline constexpr double kZetaEdges = 1.0;
/// A vertex is anchored when a control point lies within tau (mean control-point spacings):
/// closer than two spacings, the vertex has reached the surface between the points.
inline constexpr double kTauSpacings = 2.0;
/// Floor of eq. 19's selection probability (relative to the mean): flat parts keep some points.
inline constexpr double kCurvatureBeta = 0.2;
/// Energy weight w (dimensionless, eq. 15) and the stop threshold thetaE (D over the squared mean
/// target edge, eq. 18): the paper's values.
inline constexpr double kEnergyW = 0.01;
inline constexpr double kEnergyThetaE = 0.2;
/// Selections per pass (x max(control points, vertices)) of --method sdm: its finish places the
/// vertices, so the learning only has to decide the turn, and one pass per point does.
inline constexpr double kSdmEta0 = 1.0;
/// Selections per pass of the paper's method and of plain SOM: the learning alone places the
/// vertices, and 10 per point settle them (part B.1).
inline constexpr double kPaperEta0 = 10.0;
/// Restarts after foldovers (count) of the paper's method: the paper's 5-7, its lower end.
inline constexpr int kPaperEta1 = 5;
/// Energy-minimization sweeps (count) of the paper's method, a cap: the sweeps stop once D falls
/// below thetaE, and 20 bounds a fit that never gets there.
inline constexpr int kPaperEnergySweeps = 20;
/// Control points farther than this from every face take no part in the energy minimization's
/// correspondences (eq. 3's Omega_m): kEnergyReachSpacings mean control-point spacings plus
/// kEnergyReachShare of the target's diagonal, so the search stays local yet reaches a face that
/// still stands off the target.
inline constexpr double kEnergyReachSpacings = 4.0;
inline constexpr double kEnergyReachShare = 0.02;
/// Length of the foldover test's rays (mean target edges, section 3.2.3): the paper's "short
/// distance", within which a fold of the vertex's own neighbourhood lies.
inline constexpr double kFoldRayEdges = 2.0;
/// Rings (edges) within which a face the ray meets counts as the vertex's neighbourhood folded
/// over it; a face farther off is another part of the mesh (a thin part's other side).
inline constexpr std::uint32_t kFoldNearRings = 4;
/// Side of a cell of the CPU backend's winner grid (multiples of the spacing a closed surface in
/// the template's bounding box would give its vertices): about two vertices a cell.
inline constexpr double kWinnerGridCellSpacings = 1.5;
/// Selections one learning pass may make: a pass makes about 120,000 a second on this project's
/// 2-core Debian 12 machine (`sdm fit sphere:L4 assets/cow.off --method som --eta0 20`), so the
/// cap is hours. resolveParameters() refuses more, naming the option, before anything is allocated.
inline constexpr double kMaxSelectionsPerPass = 1e9;

/// Neighbourhood cut-off of the learning (eq. 10), 3D and on the sphere alike: rings beyond
/// sigma times this (sqrt(2 ln 100)) would move by less than 0.01 of the winner's step.
inline constexpr double kRingCutoffSigmas = 3.0348542587702925;
/// Selections per batch of the learning when --batch is 0 (automatic): as many as touch about
/// kAutoBatchMeshShare of the template's vertices with their neighbourhoods, since every
/// selection of a batch sees the same snapshot of the positions; within kAutoBatchMin and
/// kAutoBatchMax (a batch's neighbourhoods are held at once: docs/fitting.md, Batches).
inline constexpr double kAutoBatchMeshShare = 0.5;
inline constexpr std::size_t kAutoBatchMin = 8;
inline constexpr std::size_t kAutoBatchMax = 4096;
/// Margin (ratio) by which a template placed around its target reaches beyond every control
/// point, seen from the target's centre (the paper's assumption 2: the initial model covers the
/// target): 10 % leaves room for the points between the rays.
inline constexpr float kEnclosingMargin = 1.1f;
/// Target points (count, at most) whose directions the enclosing placement tests, every k-th of
/// the target's: the margin covers the ones between.
inline constexpr std::size_t kEnclosingRayPoints = 4000;

/// Size of a primitive target placed inside a mesh template (share of the template's mean
/// radius, part B.5): inside, every template vertex starts on the outer side of the control
/// points and can win, and 0.6 keeps the primitive clear of a template's concave parts.
inline constexpr float kPrimitiveScale = 0.6f;

// ---- Feature-size density (fit/feature_size.h) ----

/// Wanted edge length (multiples of the local feature size): a tube of radius r gets about 4
/// edges around (2 pi r / 1.5 r), enough for sphere:L4 -> cow's tail and legs.
inline constexpr double kFeatureEdgeRatio = 1.5;
/// The most a region may be denser than uniform (ratio): 128 = edges 11 times shorter, so that
/// sphere:L4 puts enough vertices along the cow's thin tail for no face to span it; 256 takes
/// so many from everywhere else that more fits need a retry.
inline constexpr double kFeatureMaxDensity = 128.0;
/// Template edges (multiples of the uniform edge) within which a target vertex counts as near
/// where the target crosses itself (--finish-sparse-at-crossings): wide enough that faces from
/// around span the overlap where CGAL's man's arms pass into his torso (1 is not), and no wider,
/// since larger faces there turn over more often (docs/fitting.md).
inline constexpr double kCrossingSparseReach = 2.0;
/// Density (ratio to uniform) near where the target crosses itself (--finish-sparse-at-crossings):
/// so low that the relaxation leaves those places to faces from around them.
inline constexpr double kCrossingSparseDensity = 0.01;

// ---- Sphere embedding (param/) ----

/// Directions (count) around a vertex tried when the progressive embedding places it: every
/// 7.5 degrees, fine enough to find the opening between its placed neighbours.
inline constexpr int kEmbeddingDirections = 48;
/// Relaxations (count) of a vertex and of the vertex it returns from, as soon as the progressive
/// embedding places it: they open the two thin faces of the split before the next vertex returns.
inline constexpr int kEmbeddingInsertionPasses = 2;
/// Sweeps (count) over every placed vertex each time the progressive embedding has grown by half:
/// the coarse levels settle before the finer ones are built on them.
inline constexpr int kEmbeddingLevelSweeps = 10;
/// Vertices (count) the progressive embedding has placed before its first level sweeps: a
/// smaller level is a handful of faces that the insertions' own relaxations settle.
inline constexpr std::size_t kEmbeddingFirstLevelVertices = 32;
/// First and longest step (share of the distance to its nearest placed neighbour) tried when the
/// progressive embedding places a returning vertex beside its parent: well off the parent, yet
/// inside the region where all its faces are positive; shorter steps are halvings of it.
inline constexpr double kEmbeddingPlacementStep = 0.3;
/// Thinness (twice the area over the longest edge squared) below which a template triangle is a
/// sliver whose own shape makes a poor reference for the embedding: it gets an equilateral one
/// of its area instead.
inline constexpr double kReferenceSliverThinness = 1e-3;
/// Height of a spherical or chart triangle below which it does not count as positive (share of
/// its longest edge): rounding the positions to float, as the output does, cannot turn over a
/// triangle this far from flat.
inline constexpr double kPositiveHeightShare = 1e-5;
/// A vertex's ring is relaxed in one gnomonic chart while every neighbour lies within this cosine
/// of it (about 78 degrees): beyond, the chart stretches the ring too much and each face is
/// measured in a chart of its own.
inline constexpr double kCommonChartCosine = 0.2;
/// Weight of the sphere-side shape term of the relaxation on the target (share of the ring's mean
/// reference area, which weighs each face's energy): an equilateral reference at this weight keeps
/// spherical triangles from going flat, so that later moves have room.
inline constexpr double kSphereShapeWeight = 0.01;
/// Regularization eps of the relaxation on the target (dimensionless, as det J): it starts at
/// kLiftedEpsStart, so that a face turned against the target costs much but finitely and gets
/// repaired, and is multiplied by kLiftedEpsDecay each sweep, down to kLiftedEpsEnd (nearly a barrier).
inline constexpr double kLiftedEpsStart = 0.01;
inline constexpr double kLiftedEpsEnd = 1e-4;
inline constexpr double kLiftedEpsDecay = 0.9;
/// Pull of a vertex toward its correspondence at the start of the relaxation (the ring's energy
/// per squared ring spacing, dimensionless): a vertex one spacing from its correspondence feels
/// about its ring's own energy, so the start's layout is kept while the faces even out.
inline constexpr double kLiftedPullStrength = 1.0;
/// Learning rate of the learning on the sphere at its start and its end (dimensionless, eq. 10):
/// lower than the 3D learning's (kEpsStart, kEpsEnd), as it refines a start already laid out on
/// the sphere (the template's map turned onto the correspondences).
inline constexpr double kSphereLearningEpsStart = 0.3;
inline constexpr double kSphereLearningEpsEnd = 0.02;
/// Neighbourhood width (rings) at the end of the learning on the sphere: below 1 / kRingCutoffSigmas
/// (0.33), the winner alone moves.
inline constexpr double kSphereLearningSigmaEnd = 0.3;
/// A feature point is drawn like this many ordinary control points (ratio to their mean weight),
/// in the 3D learning and the learning on the sphere alike: its vertex is pulled there often.
inline constexpr double kFeatureDrawWeight = 20.0;

// ---- Averaging fits (shape/, `sdm average`) ----

/// Generalized Procrustes stops when the mean moves less than this (RMS vertex move, share of
/// the mean's RMS radius): float positions carry about 1e-7 of it, so 1e-7 is as still as the
/// written mean can be.
inline constexpr double kProcrustesTolerance = 1e-7;
/// Generalized Procrustes iterations (count), a cap: each aligns every input once; one shape in
/// several poses settles in one, 100 bent and moved spheres of 40,962 vertices in four (docs/average.md),
/// and 100 bounds a set that never settles.
inline constexpr int kProcrustesMaxIterations = 100;
/// A principal mode whose variance is below this share of the total is rounding noise of the
/// Gram matrix (double's 1e-16 of its largest eigenvalue, times the inputs): it is written as
/// a zero displacement with variance 0.
inline constexpr double kMinModeVarianceShare = 1e-12;

// ---- Reading polygons (io/polygon_list.h) ----

/// Corners (count) up to which a polygon that is not convex is triangulated by ear clipping:
/// clipping costs up to n^2 times its reflex corners, and the large polygons of real files (caps,
/// discs) are convex; a larger non-convex one keeps the halving, which may overlap itself.
inline constexpr std::size_t kMaxEarClippedCorners = 2048;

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
/// Seconds between two stop checks (the fit's progress) while a fit waits for its target's sphere
/// map, computed beside the learning: a stopped or timed-out fit ends a twentieth of a second later.
inline constexpr double kTargetMapWaitCheckSeconds = 0.05;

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

/// Where the repairs try a vertex on the sphere (fractions of the way from it toward each ring
/// neighbour and each ring edge's middle): spread over its star, whose positivity test refuses
/// the points outside it.
inline constexpr std::array<double, 5> kStarDepths{0.1, 0.25, 0.45, 0.65, 0.85};
/// Fractions of the way toward the ring's centre tried as well: the centre itself evens the star.
inline constexpr std::array<double, 4> kStarCentreDepths{0.25, 0.5, 0.75, 1.0};
/// The coverage repair's depths (fractions, as kStarDepths): fewer, since each candidate costs a
/// coverage measure of the star's samples, and it tries points toward its farthest samples too.
inline constexpr std::array<double, 3> kCoverageStarDepths{0.15, 0.4, 0.7};

/// Side of a cell of the repairs' crossing grid (in mean face-box extents): a query, one face's
/// box, then meets about 2 x 2 x 2 cells of a few faces each.
inline constexpr double kCrossingGridCellExtents = 1.0;
/// Faces moved since the crossing grid was built beyond which it is built again, per square root
/// of the mesh's face count (dimensionless): every crossing query also tests the moved faces, and
/// a rebuild costs in proportion to all faces, so the cheapest interval grows with their root.
inline constexpr double kCrossingGridMovedFacesPerRoot = 2.0;
/// Factor (dimensionless) on a known upper bound of a point's distance to a mesh when it is used as
/// the radius of a closest-point search: Embree's ball test rounds, and the face at that distance
/// must still be visited.
inline constexpr float kSearchBallSlack = 1.001f;
/// Share (dimensionless) of the coordinates' magnitude by which a face's plane must lie beyond a
/// closest-point search's radius before the face is passed over unmeasured: 80 times float
/// rounding, so that a face the full measure finds inside is never passed over.
inline constexpr float kPlaneTestSlack = 1e-5f;
/// Share (dimensionless) of the coordinates' magnitude within which the faces about Embree's ray
/// hit are tested again in double: 80 times float rounding, so that every face the ray meets as
/// near as Embree's (at a shared edge or vertex, or a crossing) is among them.
inline constexpr float kRayHitRetestShare = 1e-5f;
/// At least this many moved faces (count) between rebuilds, for small meshes.
inline constexpr std::size_t kCrossingGridMinMovedFaces = 32;
/// Cells (count) a face's box may meet before the crossing grid keeps it in the list every query
/// visits instead: a sliver across a thin part would otherwise fill hundreds of cells.
inline constexpr std::size_t kCrossingGridWideCells = 64;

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
/// Share of the diagonal beyond which a face point counts as far, whatever the size of its face:
/// the coverage distance, at which the max distance of a fit starts to matter.
inline constexpr double kCoverageFarReachShare = kCoverageShare;
/// Mean template faces' areas (count) that a far face point weighs at least in the coverage
/// repair: the max distance is one point's, most often on a sliver across a gap of the target,
/// which its own area would hardly weigh.
inline constexpr double kCoverageFarPointFaceAreas = 8.0;
/// Share of the diagonal up to which the coverage repair counts a distance (a face farther off is
/// as bad as one this far: the search stays local).
inline constexpr double kCoverageDistanceCapShare = 0.05;
/// Local refinements (count) tried around faces the flip repair leaves bad. Each pass tries
/// another region, shrink and sweep count (below), since which of them mends a spot depends on
/// how far its bad faces reach and how crowded it is; twelve passes try every combination once.
/// Passes that help nothing do not end the search, since the long sweeps of passes 6-11 mend
/// spots that the short ones of passes 0-5 leave.
inline constexpr int kRefinePasses = 12;
/// Rings (count) of the first refinement region; passes cycle through it and the extra rings
/// below, since which size mends a spot depends on how far its bad faces reach.
inline constexpr int kRefineRings = 3;
/// Rings (count) added to kRefineRings on the passes of each cycle of three.
inline constexpr std::array<int, 3> kRefineExtraRings = {0, 2, 5};
/// Area (share of the reference) of the refined faces on passes 0-2 and 6-8; passes 3-5 and
/// 9-11 halve it again, for spots where a quarter does not draw in enough vertices.
inline constexpr double kRefineShrink = 0.25;
/// Relaxation sweeps (count) of a local refinement's region on passes 0-5.
inline constexpr int kRefineSweeps = 10;
/// Times kRefineSweeps on passes 6-11: a crowded spot needs longer to draw vertices in.
inline constexpr int kRefineLongSweepsFactor = 3;
/// Faces left bad (count) above which the passes with long sweeps are not tried: with a few
/// spots left, mending them spares a whole retry; with more, a retry is needed anyway.
inline constexpr std::size_t kRefineLongPassMaxBadFaces = 40;
/// Area weight of a local refinement's relaxation, times the finish's own: size counts more than
/// shape there.
inline constexpr double kRefineAreaWeight = 4.0;
/// A template whose every vertex lies within this share of the target's diagonal of the target
/// starts the finish where it is: the largest distance a fit may keep from its target (the max
/// target of docs/fitting.md), so such a template already lies on it.
inline constexpr double kOnTargetStartShare = 0.02;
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

// ---- Target preparation (docs/targets.md) ----

/// Neighbours (points) over which a cloud's average spacing is measured: the nearest ring.
inline constexpr unsigned kSpacingNeighbours = 6;
/// Neighbours (points) over which a point's distance to the cloud is judged for outliers: enough
/// that a small clump of outliers does not vouch for itself.
inline constexpr unsigned kOutlierNeighbours = 16;
/// A point whose mean distance to its neighbours exceeds this many average spacings lies off the
/// sampled surface: 4 keeps nearly all of a clean scan (bunny00's 37,706 vertices lose 75, the
/// `sample_outliers` step of `tools/bench-targets bunny-points`) and drops outliers spread
/// through its bounding box.
inline constexpr double kOutlierSpacings = 4.0;
/// A point farther than this many average spacings from the reconstructed surface is an outlier
/// of the data (it is not fitted, and coverage does not count it): scan noise stays within about
/// half a spacing, and a point this far is farther than the 1 % of the diagonal coverage allows.
inline constexpr double kOutlierSurfaceSpacings = 2.5;
/// Neighbours (points) of the jet fits that estimate normals and smooth points, and of the
/// spanning tree that orients normals: CGAL's recommended 18.
inline constexpr unsigned kNormalNeighbours = 18;
/// Poisson meshing criteria (CGAL's defaults): facet angle bound in degrees, facet radius and
/// approximation distance in average spacings.
inline constexpr double kPoissonAngleDegrees = 20.0;
inline constexpr double kPoissonRadiusSpacings = 30.0;
inline constexpr double kPoissonDistanceSpacings = 0.375;
/// The Poisson level set is meshed inside a sphere of this many data radii around an inner point,
/// and its surface points are bisected down to this fraction of the approximation distance
/// (CGAL's poisson_surface_reconstruction_delaunay: the sphere holds the whole surface, and the
/// bisection error stays far below the mesh's own distance bound).
inline constexpr double kPoissonSphereRadii = 5.0;
inline constexpr double kPoissonBisectionFraction = 1e-3;
/// Points (count) above which a cloud is subsampled before reconstruction, and the subsample's
/// size: a proxy needs no more (its surface has a few thousand vertices), and Poisson's time grows
/// with the count (`tools/bench-targets bunny-points bunny-1m`, docs/results.md: 5.8 s to prepare
/// bunny00's 37,706 vertices, 8.1 s for a million points through the 20,000-point subsample).
inline constexpr std::size_t kMaxReconstructionPoints = 40000;
inline constexpr std::size_t kReconstructionSample = 20000;
/// Seed of the subsample (a fixed one: the same cloud gives the same proxy).
inline constexpr std::uint64_t kReconstructionSampleSeed = 1;
/// Pieces (count) of a cloud's neighbour graph whose normals are oriented, each from its highest
/// point: each spanning tree is a pass over the points left (about 0.03 s over b9.ply's 22,000, from
/// the report's estimate_normals step), and a cloud in more pieces is not one sheet: the height
/// field and the wrap it goes to need no orientation.
inline constexpr std::size_t kMaxOrientedPieces = 64;
/// Share of points that may lie outside the largest piece of the neighbour graph (whose normals
/// are oriented apart from it) before the cloud counts as several sheets and is wrapped instead.
inline constexpr double kMaxUnorientedShare = 0.02;
/// Share of the surface area below which a piece is left out of the closed surface (a loose bit
/// of a scan); larger pieces are kept and joined.
inline constexpr double kMaxDroppedAreaShare = 0.01;
/// Pieces nearer than this share of the diagonal touch or overlap: a tube cannot join them
/// cleanly, and they are wrapped together instead.
inline constexpr double kMinBridgeGapShare = 1e-3;
/// Vertices (count) up to which handles are cut: the shortest-cycle search visits every vertex.
inline constexpr std::size_t kMaxHandleCutVertices = 30000;
/// Base points (count) from which the shortest cycle around a handle is searched: the shortest
/// cycle through one of them is at most about two base-point spacings longer than the shortest.
inline constexpr std::size_t kHandleCutBasePoints = 64;
/// Cosine within which a point's normal counts as along a cloud's thinnest axis (45.6 degrees):
/// roofs and ground in an aerial scan, not its walls.
inline constexpr double kHeightFieldNormalCosine = 0.7;
/// Share of a cloud's normals along its thinnest axis from which a cloud whose normals cannot be
/// oriented as one sheet is closed as a height-field slab (b9.ply: 0.96, the report's
/// height_field step of `sdm fit sphere:L5 b9.ply`; a closed shape's normals, spread over the
/// sphere: about 0.3).
inline constexpr double kMinHeightFieldShare = 0.8;
/// Depth of a height-field slab's flat bottom below its lowest point, as a share of the
/// diagonal: thick enough that the template's faces turn the slab's rim without crossing.
inline constexpr double kSlabDepthShare = 0.05;
/// A height-field slab's top triangle with an edge longer than this many average spacings of the
/// cloud bridges a gap in the scan (a wall, seen edge-on from above) and has no data on it: a
/// sampled surface's triangles through its own points have edges of one or two spacings.
inline constexpr double kHeightFieldGapSpacings = 3.0;
/// Alpha of the wraps tried, as the target's diagonal divided by these, finest first: the finest
/// that gives one genus-0 piece is kept.
inline constexpr std::array<double, 6> kWrapAlphaDivisors{120.0, 60.0, 40.0, 30.0, 20.0, 15.0};
/// Share of the data points that may lie farther than alpha outside the largest piece of a wrap
/// (the pieces around stray fragments are dropped with them).
inline constexpr double kMaxUncoveredShare = 0.005;
/// The wrap's offset as a share of its alpha (the ratio CGAL's examples use).
inline constexpr double kWrapOffsetShare = 1.0 / 30.0;
/// Triangles (count) above which the proxy is made anew, coarser (a Poisson surface through a
/// subsample of its vertices): the sphere maps and the finish cost grow with the proxy, and a fit
/// of 10,000-40,000 vertices needs no finer one.
inline constexpr std::size_t kMaxProxyTriangles = 200000;
/// How far (share of the diagonal) a fit on a simplified proxy may lie from the full data: the
/// coarser proxy's own distance to the data (a Poisson surface through a subsample), with room
/// for the fit's distance to the proxy.
inline constexpr double kSimplifiedSnapReachShare = 0.01;
/// A point within this many average spacings of a cloud's sample has data under it: a sampled
/// surface has a sample within about one spacing of every point on it.
inline constexpr double kCloudSupportSpacings = 3.0;
/// Fewest finite points a target can have: four points span a volume.
inline constexpr std::size_t kMinTargetPoints = 4;
/// A cloud whose second principal extent is below this share of its first lies on one line.
inline constexpr double kCollinearShare = 1e-6;

// ---- the Python module ----

/// Least seconds between two checks for Ctrl-C during a fit called from Python: each check takes
/// the interpreter's lock, which another Python thread may hold for its switch interval (5 ms), and
/// a user waits a twentieth of a second at most.
inline constexpr double kPythonInterruptCheckSeconds = 0.05;

}  // namespace sdm::tuning
