// The finish's coverage repair: on a template far too coarse for its target (642 vertices onto
// CGAL's cow) the lift cuts off the tips of legs, horns, ears and tail; the repair must bring
// most of them back, leave few flipped faces, and keep every vertex on the target. Its far-point
// pass must bring faces far off the target closer without adding a bad face.
#include <catch2/catch.hpp>

#include <algorithm>

#include "core/progress.h"
#include "core/tuning.h"
#include "fit/coverage_repair.h"
#include "fit/fit_support.h"
#include "fit/lifted_sphere.h"
#include "fit/sphere_maps.h"
#include "geometry/self_intersection.h"
#include "io/mesh_io.h"
#include "primitives/primitives.h"
#include "support/test_support.h"
#include "surface/face_orientation.h"

using namespace sdm;

TEST_CASE("the coverage repair brings the cut-off tips of thin parts back", "[fit][repair]") {
  FitOptions options;
  options.seed = 1;
  const test::FitRun run = test::runFitJob("sphere:L3", test::cgalMesh("cow").string(), options);
  INFO(run.outcome.report["finish"].dump());
  REQUIRE(run.outcome.finish);
  REQUIRE(run.outcome.finish->chosen.repairs.coverage);
  REQUIRE(run.outcome.finish->chosen.repairs.flips);
  const CoverageRepairResult& coverage = *run.outcome.finish->chosen.repairs.coverage;
  const FlipRepairResult& flips = *run.outcome.finish->chosen.repairs.flips;
  const std::size_t before = coverage.uncoveredBefore, after = coverage.uncoveredAfter;
  // The lift alone leaves at least a tenth of the samples beyond reach (0.7 % of the diagonal).
  REQUIRE(before * 10 >= coverage.samples);
  CHECK(after * 3 <= before);
  CHECK(coverage.moves > 0);
  // What `sdm eval` then measures, on its own samples: 0.89-0.91 without the repair, 0.97-0.99
  // with it over seeds 1-26.
  CHECK(run.quality.coverage >= 0.97);
  CHECK(run.quality.outputToTarget.p95 <= 0.006 * run.quality.targetDiagonal);
  // The report's flip figures are what `sdm eval` finds on the output.
  CHECK(run.quality.flippedFaces + run.quality.degenerateFaces == flips.flippedAfter);
  CHECK(run.quality.selfIntersectingPairs == flips.intersectingAfter);
  CHECK(run.quality.flippedFaces <= 4);
  // Still a lift: every vertex on the target.
  for (const glm::vec3& p : run.outcome.positions)
    REQUIRE(run.prepared.target->closest(p).distance <= 1e-4f * run.quality.targetDiagonal);
  CHECK(run.prepared.problem.triangles == run.prepared.welded.triangles);
}

TEST_CASE("the repairs move the same vertices to the same places on one thread and on two", "[fit][repair]") {
  // Both repairs measure a star's candidates side by side; which candidate wins must not depend
  // on that (the coverage repair's hints of nearest target faces are shared between them).
  FitOptions options;
  options.seed = 2;
  options.finishRetries = 0;
  options.threads = 1;
  const test::FitRun one = test::runFitJob("sphere:L3", test::cgalMesh("cow").string(), options);
  options.threads = 2;
  const test::FitRun two = test::runFitJob("sphere:L3", test::cgalMesh("cow").string(), options);
  REQUIRE(one.outcome.finish);
  REQUIRE(two.outcome.finish);
  REQUIRE(one.outcome.finish->chosen.repairs.coverage);
  CHECK(one.outcome.finish->chosen.repairs.coverage->moves > 0);
  CHECK(one.outcome.finish->chosen.repairs.flips->moves > 0);
  CHECK(two.outcome.finish->chosen.repairs.coverage->moves == one.outcome.finish->chosen.repairs.coverage->moves);
  REQUIRE(two.outcome.positions.size() == one.outcome.positions.size());
  std::size_t different = 0;
  for (std::size_t v = 0; v < one.outcome.positions.size(); ++v) different += two.outcome.positions[v] != one.outcome.positions[v];
  CHECK(different == 0);
}

namespace {

// What `sdm eval` counts on a lifted mesh: faces flipped or degenerate, and crossing pairs.
struct Defects {
  std::size_t flipped = 0, crossing = 0;
};
Defects defectsOf(const LiftedMesh& mesh, std::span<const glm::uvec3> triangles, const TargetSurface& target) {
  const std::vector<glm::vec3> positions(mesh.surface.begin(), mesh.surface.end());
  const FaceOrientation orientation = classifyFaceOrientation(positions, triangles, target);
  return {orientation.flipped.size() + orientation.degenerate.size(), findSelfIntersections(TriangleScene(positions, triangles)).size()};
}

// Faces with a point farther than `reach` from the target, on a grid of 28 points per face (finer
// than the repair's four), and the farthest such distance.
struct FarFaces {
  std::size_t count = 0;
  double farthest = 0.0;
};
FarFaces farFacesOf(const LiftedMesh& mesh, std::span<const glm::uvec3> triangles, const TargetSurface& target, double reach) {
  constexpr int kSteps = 6;
  FarFaces out;
  for (const glm::uvec3& t : triangles) {
    double face = 0.0;
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; i + j <= kSteps; ++j) {
        const double u = double(i) / kSteps, v = double(j) / kSteps;
        const glm::vec3 p(u * mesh.surface[t.x] + v * mesh.surface[t.y] + (1.0 - u - v) * mesh.surface[t.z]);
        face = std::max(face, double(target.closest(p).distance));
      }
    out.count += face > reach;
    out.farthest = std::max(out.farthest, face);
  }
  return out;
}

}  // namespace

TEST_CASE("the far-point pass brings faces standing far off the target closer and adds no bad face", "[fit][repair]") {
  // A level-3 icosphere lifted onto CGAL's cow through the cow's sphere map, with no relaxation:
  // its long faces span the gaps between the legs and cut across the head, far off the target.
  const test::CoarseLift lift("cow");
  const TargetSurface& target = lift.target;
  const std::span<const glm::uvec3> triangles = lift.sphere.triangles;
  const double reach = tuning::kCoverageFarReachShare * target.diagonal();
  const FarFaces farBefore = farFacesOf(lift.start, triangles, target, reach);
  const Defects defectsBefore = defectsOf(lift.start, triangles, target);
  REQUIRE(farBefore.count >= 20);

  CoverageRepairOptions options;
  options.farPoints = true;
  LiftedMesh weighted = lift.start;
  const CoverageRepairResult pass = repairCoverage(lift.atlas, lift.topology, triangles, target, {}, weighted, options);
  // The same faces looked at, their far points weighed by their own faces' areas only.
  options.farPointFaceAreas = 0.0;
  LiftedMesh unweighted = lift.start;
  const CoverageRepairResult plain = repairCoverage(lift.atlas, lift.topology, triangles, target, {}, unweighted, options);

  const FarFaces farAfter = farFacesOf(weighted, triangles, target, reach);
  const FarFaces farPlain = farFacesOf(unweighted, triangles, target, reach);
  const Defects defectsAfter = defectsOf(weighted, triangles, target);
  INFO("far faces " << farBefore.count << " -> " << farAfter.count << " (unweighted " << farPlain.count << ", farthest " << farPlain.farthest / target.diagonal() << "), farthest "
                    << farBefore.farthest / target.diagonal() << " -> " << farAfter.farthest / target.diagonal() << " of the diagonal; pass "
                    << pass.farFacesBefore << " -> " << pass.farFacesAfter << " in " << pass.moves << " moves; flipped "
                    << defectsBefore.flipped << " -> " << defectsAfter.flipped << ", crossing " << defectsBefore.crossing << " -> "
                    << defectsAfter.crossing);
  CHECK(pass.farFacesBefore > 0);
  CHECK(plain.farFacesBefore == pass.farFacesBefore);
  CHECK(pass.moves > 0);
  CHECK(pass.farFacesAfter * 2 <= pass.farFacesBefore);
  CHECK(farAfter.count * 2 <= farBefore.count);
  CHECK(farAfter.farthest < farBefore.farthest);
  // The weight is what draws the farthest in: by their own faces' areas alone, far points weigh
  // too little against the samples' coverage.
  CHECK(farAfter.farthest < farPlain.farthest);
  // No move adds what `sdm eval` counts.
  CHECK(defectsAfter.flipped <= defectsBefore.flipped);
  CHECK(defectsAfter.crossing <= defectsBefore.crossing);
  // Still a lift: every vertex on the target.
  for (const glm::dvec3& z : weighted.surface) REQUIRE(target.closest(glm::vec3(z)).distance <= 1e-4f * target.diagonal());
}
