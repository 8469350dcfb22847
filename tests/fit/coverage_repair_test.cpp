// The finish's coverage repair: on a template far too coarse for its target (642 vertices onto
// CGAL's cow) the lift cuts off the tips of legs, horns, ears and tail; the repair must bring
// most of them back, leave few flipped faces, and keep every vertex on the target.
#include <catch2/catch.hpp>

#include "fit/fit_support.h"
#include "support/test_support.h"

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
  // What `sdm eval` then measures, on its own samples.
  CHECK(run.quality.coverage >= 0.98);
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
