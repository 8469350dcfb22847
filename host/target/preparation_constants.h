#pragma once
// Every tuned number of the target preparation, with its unit and the reason for its value.
#include <array>
#include <cstddef>
#include <cstdint>

namespace sdm {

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

}  // namespace sdm
