// The finish's repair step: on a template far too coarse for its target (642 vertices onto
// CGAL's cow) the lift leaves flipped and crossing faces; the repair must remove most of them,
// never add a degenerate face, and report what `sdm eval` then measures.
#include <catch2/catch.hpp>

#include "fit/fit_support.h"
#include "support/test_support.h"

using namespace sdm;

TEST_CASE("the repair after the lift removes flipped and self-intersecting faces", "[fit][repair]") {
  FitOptions options;
  options.seed = 1;
  const test::FitRun run = test::runFitJob("sphere:L3", test::cgalMesh("cow").string(), options);
  const nlohmann::json& repair = run.outcome.report["finish"]["flip_repair"];
  INFO(repair.dump());
  const std::size_t flippedBefore = repair["flipped_before"], flippedAfter = repair["flipped_after"];
  const std::size_t crossingBefore = repair["intersecting_before"], crossingAfter = repair["intersecting_after"];
  // The lift alone leaves dozens of each on this case.
  REQUIRE(flippedBefore >= 10);
  REQUIRE(crossingBefore >= 10);
  CHECK(flippedAfter * 4 <= flippedBefore);
  CHECK(crossingAfter * 4 <= crossingBefore);
  CHECK(repair["moves"].get<std::size_t>() > 0);
  // What it reports is what the evaluation finds (it counts degenerate faces with the flipped).
  CHECK(run.quality.flippedFaces + run.quality.degenerateFaces == flippedAfter);
  CHECK(run.quality.selfIntersectingPairs == crossingAfter);
  CHECK(run.quality.degenerateFaces == 0);
  CHECK(run.prepared.problem.triangles == run.prepared.welded.triangles);
}
