// A template that already lies on its target starts the finish where it is (fold_free_finish.cpp,
// onTargetStart), so that fitting a fit again, or a mesh onto itself, keeps its vertices; a
// template away from the target, or one that would turn faces over there, starts from its sphere
// map as before.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <algorithm>

#include "fit/fit_support.h"
#include "io/mesh_io.h"
#include "support/test_support.h"

using namespace sdm;

namespace {

std::string firstStart(const test::FitRun& run) {
  return run.outcome.report["finish"]["attempts"]["first_start"].get<std::string>();
}

}  // namespace

TEST_CASE("a mesh fitted onto itself keeps its vertices where they are", "[fit]") {
  const std::string blobby = test::cgalMesh("blobby").string();
  const test::FitRun run = test::runFitJob(blobby, blobby);
  CHECK(firstStart(run) == "template on the target");
  CHECK(run.quality.flippedFaces == 0);
  CHECK(run.quality.selfIntersectingPairs == 0);
  // Every vertex within a thousandth of the diagonal of where it was (from its sphere map, the
  // finish slides them along the surface by about 1.6 % of the diagonal, median).
  const std::vector<glm::vec3>& rest = run.prepared.problem.rest;
  REQUIRE(rest.size() == run.outcome.positions.size());
  float worst = 0.0f;
  for (std::size_t v = 0; v < rest.size(); ++v) worst = std::max(worst, glm::distance(rest[v], run.outcome.positions[v]));
  CHECK(worst <= 1e-3f * run.prepared.target->diagonal());
}

TEST_CASE("a template that would turn faces over on the target starts from its sphere map", "[fit]") {
  // blobby with two neighbouring vertices swapped: it lies on the target, but its faces there
  // turn over when taken onto the target's sphere.
  Mesh folded = readMesh(test::cgalMesh("blobby"));
  const glm::uvec3 t = folded.triangles.front();
  std::swap(folded.positions[t.x], folded.positions[t.y]);
  const auto path = test::scratchDir("on-target-start") / "folded.off";
  writeMesh(folded, path);
  const test::FitRun run = test::runFitJob(path.string(), test::cgalMesh("blobby").string());
  CHECK(firstStart(run) == "template's sphere map");
}

TEST_CASE("a template away from the target starts from its sphere map", "[fit]") {
  const test::FitRun run = test::runFitJob("sphere:L3", test::cgalMesh("blobby").string());
  CHECK(firstStart(run) == "template's sphere map");
}
