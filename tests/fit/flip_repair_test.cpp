// The finish's repair step: on a template far too coarse for its target (642 vertices onto
// CGAL's cow) the lift leaves flipped and crossing faces; the repair must remove most of them,
// never add a degenerate face, and report what `sdm eval` then measures.
#include <catch2/catch.hpp>

#include <algorithm>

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

TEST_CASE("the last repair, on the target, adds no flipped or crossing face", "[fit][repair]") {
  // Sphere level 4 onto CGAL's cow, seed 4, one attempt: faces at the tail, where the cow crosses
  // itself, stay bad after the moves on the sphere, and the repair on the target moves vertices
  // off their sphere places there.
  FitOptions options;
  options.seed = 4;
  options.finishRetries = 0;
  const test::FitRun run = test::runFitJob("sphere:L4", test::cgalMesh("cow").string(), options);
  const nlohmann::json& surface = run.outcome.report["finish"]["surface_repair"];
  INFO(surface.dump());
  REQUIRE(surface.is_object());
  CHECK(surface["moves"].get<std::size_t>() > 0);
  CHECK(surface["flipped_after"].get<std::size_t>() <= surface["flipped_before"].get<std::size_t>());
  CHECK(surface["intersecting_after"].get<std::size_t>() <= surface["intersecting_before"].get<std::size_t>());
  CHECK(run.quality.flippedFaces + run.quality.degenerateFaces == surface["flipped_after"].get<std::size_t>());
  CHECK(run.quality.selfIntersectingPairs == surface["intersecting_after"].get<std::size_t>());
  for (const glm::vec3& p : run.outcome.positions) CHECK(run.prepared.target->closest(p).distance <= 1e-5f * run.quality.targetDiagonal);
}

TEST_CASE("a finish that leaves bad faces is tried again from a tilted turn, and the best attempt is kept", "[fit][repair]") {
  // CGAL's cow onto the capped cylinder, seed 1: the first attempt leaves a flipped face, the
  // first retry none, so no second retry is made.
  FitOptions options;
  options.seed = 1;
  const std::string cow = test::cgalMesh("cow").string();
  const test::FitRun run = test::runFitJob(cow, "cylinder", options);
  const nlohmann::json& attempts = run.outcome.report["finish"]["attempts"];
  INFO(attempts.dump());
  const std::vector<std::size_t> bad = attempts["bad_faces"];
  REQUIRE(bad.size() == 2);
  CHECK(bad.front() > 0);
  CHECK(bad.back() == 0);
  CHECK(run.quality.flippedFaces + run.quality.degenerateFaces + run.quality.selfIntersectingPairs == 0);
  // Without retries: the first attempt only.
  options.finishRetries = 0;
  const test::FitRun once = test::runFitJob(cow, "cylinder", options);
  CHECK(once.outcome.report["finish"]["attempts"]["bad_faces"].size() == 1);
  CHECK(once.quality.flippedFaces + once.quality.degenerateFaces + once.quality.selfIntersectingPairs == bad.front());
}
