// The issue's public cases at full size (docs/results.md has the figures of every case and
// seed): slower than the rest of tests/fit, tagged [slow].
#include <catch2/catch.hpp>

#include <algorithm>

#include "fit/fit_support.h"
#include "support/test_support.h"

using namespace sdm;

namespace {

// The issue's targets for a template fitted onto a CGAL mesh: 0 flipped, 0 crossing and 0
// degenerate faces, coverage >= 99.5 %, p95 <= 0.3 % and max <= 2 % of the diagonal, face list kept.
void checkIssueTargets(const std::string& templateInput, const std::string& cgalName) {
  FitOptions options;
  options.seed = 1;
  const test::FitRun run = test::runFitJob(templateInput, test::cgalMesh(cgalName).string(), options);
  const QualityReport& q = run.quality;
  INFO(q.toJson().dump());
  CHECK(q.flippedFaces == 0);
  CHECK(q.selfIntersectingPairs == 0);
  CHECK(q.degenerateFaces == 0);
  CHECK(q.coverage >= 0.995);
  CHECK(q.outputToTarget.p95 <= 0.003 * q.targetDiagonal);
  CHECK(q.outputToTarget.max <= 0.02 * q.targetDiagonal);
  CHECK(run.prepared.problem.triangles == run.prepared.welded.triangles);
}

// The issue's targets for a mesh fitted onto a primitive: 0 flipped, 0 crossing and 0 degenerate
// faces, every vertex on the primitive's exact surface (within 1e-5 of its radius), face list kept.
void checkOnPrimitive(const std::string& cgalName, const std::string& primitive) {
  FitOptions options;
  options.seed = 1;
  const test::FitRun run = test::runFitJob(test::cgalMesh(cgalName).string(), primitive, options);
  const QualityReport& q = run.quality;
  INFO(q.toJson().dump());
  CHECK(q.flippedFaces == 0);
  CHECK(q.selfIntersectingPairs == 0);
  CHECK(q.degenerateFaces == 0);
  const float radius = run.prepared.inputs["target"]["primitive"]["radius"].get<float>();
  float farthest = 0.0f;
  for (const glm::vec3& p : run.outcome.positions) farthest = std::max(farthest, run.prepared.target->closest(p).distance);
  CHECK(farthest <= 1e-5f * radius);
  CHECK(run.prepared.problem.triangles == run.prepared.welded.triangles);
}

}  // namespace

TEST_CASE("sphere level 5 onto bunny00 meets the issue's targets (seed 1)", "[fit][slow]") {
  checkIssueTargets("sphere:L5", "bunny00");
}

TEST_CASE("sphere level 4 onto the cow meets the issue's targets (seed 1)", "[fit][slow]") {
  // Seeds 1-6 but 4 meet them all; seed 4 leaves 2 flipped faces and 11 crossing pairs on the
  // tail, where the cow's own surface crosses itself (docs/results.md).
  checkIssueTargets("sphere:L4", "cow");
}

TEST_CASE("bunny00 onto the sphere meets the issue's targets (seed 1)", "[fit][slow]") {
  checkOnPrimitive("bunny00", "sphere");
}

TEST_CASE("the cow onto the capped cylinder meets the issue's targets (seed 1)", "[fit][slow]") {
  // Seeds 1-6 all do since the template's sphere map is made with the relaxation's area weight
  // (docs/fitting.md, step 2); seeds 1, 3 and 4 on the first retry.
  checkOnPrimitive("cow", "cylinder");
}
