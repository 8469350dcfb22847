// Whole fits on small cases: fold-free, on the surface, the face list kept, reproducible.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "fit/fit_support.h"
#include "io/mesh_io.h"
#include "primitives/primitives.h"
#include "support/test_support.h"

using namespace sdm;

namespace {

// Largest distance from a vertex of the fit to the target surface, relative to its diagonal.
double offSurface(const test::FitRun& run) {
  double worst = 0.0;
  for (const glm::vec3& p : run.outcome.positions)
    worst = std::max(worst, double(run.prepared.target->closest(p).distance));
  return worst / run.prepared.target->diagonal();
}

}  // namespace

TEST_CASE("sphere level 3 onto an ellipsoid: fold-free and on the surface", "[fit]") {
  const test::FitRun run = test::runFitJob("sphere:L3", "ellipsoid");
  CHECK(run.quality.flippedFaces == 0);
  CHECK(run.quality.selfIntersectingPairs == 0);
  CHECK(run.quality.degenerateFaces == 0);
  CHECK(run.quality.coverage >= 0.995);
  CHECK(offSurface(run) < 1e-5);
  // The written file, read back, has the template's face list (the template built anew here).
  const auto path = test::scratchDir("fit-face-list") / "fit.glb";
  writeMesh(fittedMesh(run.prepared, run.outcome.positions), path);
  const Mesh written = readMesh(path);
  const Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L3"));
  CHECK(written.triangles == sphere.triangles);
  CHECK(written.vertexCount() == sphere.vertexCount());
}

TEST_CASE("sphere level 3 onto CGAL's blobby: fold-free, covering, close", "[fit]") {
  const test::FitRun run = test::runFitJob("sphere:L3", test::cgalMesh("blobby").string());
  CHECK(run.quality.flippedFaces == 0);
  CHECK(run.quality.selfIntersectingPairs == 0);
  // 642 vertices cannot reach into every one of blobby's small bumps: most of it, not all.
  CHECK(run.quality.coverage >= 0.97);
  CHECK(run.quality.outputToTarget.max <= 0.03 * run.quality.targetDiagonal);
  CHECK(offSurface(run) < 1e-4);
}

TEST_CASE("CGAL's blobby onto a sphere: every vertex on it, nothing flipped", "[fit]") {
  const test::FitRun run = test::runFitJob(test::cgalMesh("blobby").string(), "sphere");
  CHECK(run.quality.flippedFaces == 0);
  CHECK(run.quality.selfIntersectingPairs == 0);
  CHECK(run.quality.degenerateFaces == 0);
  const nlohmann::json& placed = run.prepared.inputs["target"];
  const double radius = placed["primitive"]["radius"].get<double>();
  const auto& t = placed["placement"]["translation"];
  const glm::dvec3 centre(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
  for (const glm::vec3& p : run.outcome.positions) REQUIRE(std::fabs(glm::length(glm::dvec3(p) - centre) - radius) < 1e-5 * radius);
}

TEST_CASE("onto a sphere neither the learning nor the relaxation runs, and onto an ellipsoid both do", "[fit]") {
  // Every turn of the template's sphere map fits a sphere alike; the placed template gives it, and
  // the map itself is the relaxed shape.
  FitOptions options;
  const test::FitRun one = test::runFitJob(test::cgalMesh("blobby").string(), "sphere", options);
  CHECK(one.outcome.report["learning"]["passes"].empty());
  CHECK(one.outcome.report["learning"].contains("skipped"));
  CHECK(one.outcome.report["finish"]["relax"]["sweeps"] == 0);
  CHECK(one.quality.flippedFaces == 0);
  CHECK(one.quality.selfIntersectingPairs == 0);
  CHECK(one.quality.degenerateFaces == 0);
  // Asked for, the sweeps run.
  options.finishSweeps = 5;
  const test::FitRun relaxed = test::runFitJob(test::cgalMesh("blobby").string(), "sphere", options);
  CHECK(relaxed.outcome.report["finish"]["relax"]["sweeps"] == 5);
  // Onto an ellipsoid the learning's correspondences choose the turn: it runs, and so does the relaxation.
  options.finishSweeps = 0;
  const test::FitRun ellipsoid = test::runFitJob(test::cgalMesh("blobby").string(), "ellipsoid", options);
  CHECK_FALSE(ellipsoid.outcome.report["learning"]["passes"].empty());
  CHECK(ellipsoid.outcome.report["finish"]["relax"]["sweeps"].get<int>() > 0);
}

TEST_CASE("the same seed gives the same fit, another seed another one", "[fit]") {
  FitOptions options;
  options.seed = 7;
  const test::FitRun a = test::runFitJob("sphere:L2", "ellipsoid", options);
  const test::FitRun b = test::runFitJob("sphere:L2", "ellipsoid", options);
  CHECK(a.outcome.positions == b.outcome.positions);
  options.seed = 8;
  const test::FitRun c = test::runFitJob("sphere:L2", "ellipsoid", options);
  CHECK(a.outcome.positions != c.outcome.positions);
}

TEST_CASE("feature constraints end on their points", "[fit]") {
  const auto dir = test::scratchDir("fit-features");
  const auto features = dir / "features.json";
  // Three icosphere vertices far apart, pinned to the ellipsoid points in their directions turned
  // by 90 degrees about z: a consistent correspondence the fit would not find by itself.
  const Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L3"));
  nlohmann::json list = nlohmann::json::array();
  for (std::uint32_t v : {0u, 3u, 4u}) {
    const glm::vec3 d = glm::normalize(sphere.positions[v]);
    const glm::vec3 turned(-d.y, d.x, d.z);
    const glm::vec3 radii(1.0f, 0.75f, 0.5f);
    const glm::vec3 point = turned / glm::length(turned / radii);  // on the ellipsoid, along `turned`
    list.push_back({{"vertex", v}, {"point", {point.x, point.y, point.z}}});
  }
  test::writeFile(features, nlohmann::json{{"features", list}}.dump());
  FitOptions options;
  const test::FitRun run = test::runFitJob("sphere:L3", "ellipsoid:radii=1x0.75x0.5", options, features.string());
  const double diagonal = run.prepared.target->diagonal();
  for (const ResolvedFeature& f : run.prepared.problem.features)
    CHECK(glm::length(run.outcome.positions[f.vertex] - f.point) <= 1e-4 * diagonal);
  CHECK(run.quality.flippedFaces == 0);
  REQUIRE(run.outcome.finish);
  CHECK(run.outcome.finish->featuresForced == 0);
}

TEST_CASE("paper and som methods run and report", "[fit]") {
  for (FitMethod method : {FitMethod::Paper, FitMethod::Som}) {
    FitOptions options;
    options.method = method;
    options.eta0 = 2.0;
    const test::FitRun run = test::runFitJob("sphere:L2", "ellipsoid", options);
    CHECK(run.outcome.report.contains("learning"));
    CHECK(run.outcome.positions.size() == 162);
  }
}
