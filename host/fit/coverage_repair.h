#pragma once
// A repair of the fold-free finish for coverage: where the lifted fit leaves parts of the target
// far from every face (the tips of legs, horns, tails and ears, which a face's chord cuts off),
// the vertices around them move on the sphere, within their stars, toward the uncovered target
// points. Samples of the target are located on the template's sphere, so each star knows which
// part of the target its faces stand for (the lift is one-to-one); a move is kept when the star's
// faces come closer to that part and no face around the vertex gets more flipped or crosses more
// faces (star_mover.h).
#include <cstdint>
#include <span>

#include "core/progress.h"
#include "core/tuning.h"
#include "geometry/mesh_topology.h"
#include "param/lifted_relaxation.h"
#include "param/spherical_atlas.h"
#include "surface/target_surface.h"

namespace sdm {

struct CoverageRepairOptions {
  int rounds = tuning::kCoverageRepairRounds;  // passes over the vertices around uncovered samples (0: none)
  double samplesPerFace = tuning::kCoverageSamplesPerFace;
  double reachFraction = tuning::kCoverageReachShare;          // samples farther than this are uncovered
  double faceReachFraction = tuning::kCoverageFaceReachShare;  // faces farther than this from the target count too
  // A far-point pass: only faces with a point farther than farReachFraction from the target are
  // looked at, and such points weigh at least farPointFaceAreas mean template faces' areas (the
  // max distance is one point's, most often on a sliver across a gap of the target).
  bool farPoints = false;
  double farReachFraction = tuning::kCoverageFarReachShare;
  double farPointFaceAreas = tuning::kCoverageFarPointFaceAreas;
  std::uint64_t seed = 1;
  ProgressSink* progress = nullptr;  // hears of each pass (and may stop the fit there by throwing)
};

struct CoverageRepairResult {
  std::size_t samples = 0;
  std::size_t uncoveredBefore = 0, uncoveredAfter = 0;  // samples farther than the reach
  std::size_t farFacesBefore = 0, farFacesAfter = 0;    // far-point pass: faces with a point beyond the far reach
  std::size_t moves = 0;
  int rounds = 0;
  double seconds = 0.0;
};

/// Vertices with `fixed` set stay.
CoverageRepairResult repairCoverage(const SphericalAtlas& atlas, const MeshTopology& topology,
                                    std::span<const glm::uvec3> triangles, const TargetSurface& target,
                                    std::span<const std::uint8_t> fixed, LiftedMesh& mesh,
                                    const CoverageRepairOptions& options);

}  // namespace sdm
