// The finish's repair step: on a template far too coarse for its target (642 vertices onto
// CGAL's cow) the lift leaves flipped and crossing faces; the repair must remove most of them,
// never add a degenerate face, and report what `sdm eval` then measures.
#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <tbb/parallel_for.h>

#include <algorithm>

#include "fit/fit_support.h"
#include "fit/flip_repair.h"
#include "fit/lifted_sphere.h"
#include "fit/star_mover.h"
#include "geometry/self_intersection.h"
#include "geometry/triangle_scene.h"
#include "param/lifted_relaxation.h"
#include "surface/face_orientation.h"
#include "io/mesh_io.h"
#include "primitives/primitives.h"
#include "support/test_support.h"

using namespace sdm;

namespace {

// A target that passes through itself (a sphere whose north cap is pushed down through its south
// side): a fit that follows it crosses itself there, on every attempt and every seed.
// `capAbove`: the height above which the cap is pushed down by `push` (a higher one pierces less).
std::string piercedSphere(float capAbove = 0.6f, float push = 1.9f) {
  Mesh pierced = makePrimitive(parsePrimitiveSpec("sphere:L2"));
  for (glm::vec3& p : pierced.positions)
    if (p.z > capAbove) p.z -= push;
  const auto path = test::scratchDir("repair-pierced") / ("pierced-" + std::to_string(capAbove) + "-" + std::to_string(push) + ".off");
  writeMesh(pierced, path);
  return path.string();
}

}  // namespace

TEST_CASE("the repair after the lift removes flipped and self-intersecting faces", "[fit][repair]") {
  FitOptions options;
  options.seed = 1;
  const test::FitRun run = test::runFitJob("sphere:L3", test::cgalMesh("cow").string(), options);
  REQUIRE(run.outcome.finish);
  REQUIRE(run.outcome.finish->chosen.repairs.flips);
  const FlipRepairResult& repair = *run.outcome.finish->chosen.repairs.flips;
  INFO(run.outcome.report["finish"]["flip_repair"].dump());
  const std::size_t flippedBefore = repair.flippedBefore, flippedAfter = repair.flippedAfter;
  const std::size_t crossingBefore = repair.intersectingBefore, crossingAfter = repair.intersectingAfter;
  // The lift alone leaves dozens of each on this case.
  REQUIRE(flippedBefore >= 10);
  REQUIRE(crossingBefore >= 10);
  CHECK(flippedAfter * 4 <= flippedBefore);
  CHECK(crossingAfter * 4 <= crossingBefore);
  CHECK(repair.moves > 0);
  // What it reports is what the evaluation finds (it counts degenerate faces with the flipped).
  CHECK(run.quality.flippedFaces + run.quality.degenerateFaces == flippedAfter);
  CHECK(run.quality.selfIntersectingPairs == crossingAfter);
  CHECK(run.quality.degenerateFaces == 0);
  CHECK(run.prepared.problem.triangles == run.prepared.welded.triangles);
}

TEST_CASE("the last repair, on the target, mends a fold and adds no flipped or crossing face", "[fit][repair]") {
  // Target: an ellipsoid, mapped to the sphere radially; template: a level-3 icosphere lifted onto
  // it, with one vertex pushed past its neighbour so that the faces around it fold over.
  const Mesh ellipsoid = makePrimitive(parsePrimitiveSpec("ellipsoid"));
  const SphericalAtlas atlas(ellipsoid.positions, ellipsoid.normals, ellipsoid.triangles, test::radialSphere(ellipsoid.positions));
  const TargetSurface target(ellipsoid.positions, ellipsoid.triangles, nullptr, 0, 1);
  const Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L3"));
  const MeshTopology topology(sphere.positions.size(), sphere.triangles);
  std::vector<glm::dvec3> directions = test::radialSphere(sphere.positions);
  const std::uint32_t pushed = 0, past = topology.ring(pushed)[0];
  directions[pushed] = glm::normalize(directions[past] + 0.7 * (directions[past] - directions[pushed]));
  LiftedMesh mesh = test::liftedOnto(atlas, std::move(directions));
  const auto surfacePositions = [&] {
    std::vector<glm::vec3> out;
    for (const glm::dvec3& z : mesh.surface) out.emplace_back(z);
    return out;
  };
  REQUIRE(!classifyFaceOrientation(surfacePositions(), sphere.triangles, target).flipped.empty());

  const FlipRepairResult repair =
      repairFlips(atlas, topology, sphere.triangles, target, {}, mesh, tuning::kFlipRepairRounds, RepairMoves::onSurface);
  INFO("flipped " << repair.flippedBefore << " -> " << repair.flippedAfter << ", crossing " << repair.intersectingBefore
                  << " -> " << repair.intersectingAfter << ", moves " << repair.moves);
  CHECK(repair.flippedBefore > 0);
  CHECK(repair.moves > 0);
  CHECK(repair.flippedAfter == 0);
  CHECK(repair.intersectingAfter == 0);
  // What it reports is what an independent count of the result finds, and it stays on the target.
  const std::vector<glm::vec3> after = surfacePositions();
  const FaceOrientation orientation = classifyFaceOrientation(after, sphere.triangles, target);
  CHECK(orientation.flipped.empty());
  CHECK(orientation.degenerate.empty());
  CHECK(findSelfIntersections(TriangleScene(after, sphere.triangles)).empty());
  for (const glm::vec3& p : after) CHECK(target.closest(p).distance <= 1e-5f * target.diagonal());
}

TEST_CASE("a finish that leaves bad faces is tried again from a tilted turn, and the best attempt is kept", "[fit][repair]") {
  // Onto a target that passes through itself, every attempt leaves bad faces.
  const std::string target = piercedSphere();
  FitOptions options;
  options.seed = 1;
  options.finishRetries = 2;
  options.finishRefinePasses = 0;  // the retries are under test, not what they run
  options.finishCoverageRounds = 0;
  const test::FitRun run = test::runFitJob("sphere:L2", target, options);
  REQUIRE(run.outcome.finish);
  INFO(run.outcome.report["finish"]["attempts"].dump());
  const std::vector<std::size_t>& bad = run.outcome.finish->badFacesPerAttempt;
  REQUIRE(bad.front() > 0);
  // Attempts go on while faces are left bad, up to the retries, and stop at the first clean one.
  CHECK(bad.size() >= 2);
  CHECK(bad.size() <= 3);
  for (std::size_t k = 0; k + 1 < bad.size(); ++k) CHECK(bad[k] > 0);
  if (bad.size() < 3) CHECK(bad.back() == 0);
  // The best attempt is the one kept: the result has its count (as the flip repair counts it).
  const std::size_t best = *std::min_element(bad.begin(), bad.end());
  CHECK(run.quality.flippedFaces + run.quality.degenerateFaces + run.quality.selfIntersectingPairs == best);
  // The report says so in words.
  CHECK(run.outcome.report["finish"]["fold_free"] == false);
  CHECK_THAT(run.outcome.report["finish"]["not_fold_free"].get<std::string>(),
             Catch::Contains(std::to_string(best) + " faces are left") && Catch::Contains(std::to_string(bad.size()) + " attempts"));
  // It says where: the faces left bad lie where the cap passes through the sphere.
  const nlohmann::json& crossings = run.outcome.report["finish"]["target_crossings"];
  CHECK(crossings["pairs"].get<std::size_t>() > 0);
  CHECK(crossings["bad_faces_there"].get<std::size_t>() > 0);
  CHECK(crossings["bad_faces_there"].get<std::size_t>() <= crossings["bad_faces"].get<std::size_t>());
  CHECK_THAT(run.outcome.report["finish"]["not_fold_free"].get<std::string>(), Catch::Contains("where the target crosses itself"));
  // Without retries: the first attempt only, with the first count.
  options.finishRetries = 0;
  const test::FitRun once = test::runFitJob("sphere:L2", target, options);
  REQUIRE(once.outcome.finish);
  REQUIRE(once.outcome.finish->badFacesPerAttempt.size() == 1);
  CHECK(once.outcome.finish->badFacesPerAttempt[0] == bad.front());
}

TEST_CASE("refinement passes that mend nothing do not end the refinement: every pass runs while faces are left bad", "[fit][repair]") {
  // Onto a target that passes through itself (a wide cap pushed through, which leaves some bad
  // faces, fewer than the long passes allow), faces stay bad whatever a pass does, so no pass
  // empties the list and every one of them must run, those with long sweeps included.
  FitOptions options;
  options.seed = 1;
  options.finishRetries = 0;
  const test::FitRun run = test::runFitJob("sphere:L2", piercedSphere(0.2f, 1.7f), options);
  REQUIRE(run.outcome.finish);
  const RepairStage& repairs = run.outcome.finish->chosen.repairs;
  REQUIRE(repairs.refinement);
  INFO(run.outcome.report["finish"]["refinement"].dump() << " " << run.outcome.report["finish"]["flip_repair"].dump());
  REQUIRE(repairs.flips);
  REQUIRE(repairs.flips->remaining.size() > 0);
  // Few enough left that the long passes are allowed.
  REQUIRE(repairs.flips->flippedAfter + repairs.flips->intersectingAfter <= tuning::kRefineLongPassMaxBadFaces);
  CHECK(repairs.refinement->passes == tuning::kRefinePasses);
}

TEST_CASE("retries run side by side give the result of retries run one after the other", "[fit][repair]") {
  // Every attempt onto a target that passes through itself leaves bad faces, so all three run and
  // the second and third are the pair run side by side.
  const std::string target = piercedSphere();
  FitOptions options;
  options.seed = 3;
  options.finishRetries = 2;
  options.finishRefinePasses = 0;
  options.finishCoverageRounds = 0;
  options.threads = 1;  // one after the other
  const test::FitRun sequential = test::runFitJob("sphere:L2", target, options);
  options.threads = 2;  // side by side
  const test::FitRun sideBySide = test::runFitJob("sphere:L2", target, options);
  REQUIRE(sequential.outcome.finish);
  REQUIRE(sideBySide.outcome.finish);
  REQUIRE(sequential.outcome.finish->badFacesPerAttempt.size() == 3);
  CHECK(sideBySide.outcome.finish->badFacesPerAttempt == sequential.outcome.finish->badFacesPerAttempt);
  REQUIRE(sideBySide.outcome.positions.size() == sequential.outcome.positions.size());
  std::size_t different = 0;
  for (std::size_t v = 0; v < sequential.outcome.positions.size(); ++v)
    different += sideBySide.outcome.positions[v] != sequential.outcome.positions[v];
  CHECK(different == 0);
}

namespace {

// A level-3 icosphere lifted onto an ellipsoid, its north cap then pushed down through its south
// side: the stars there cross many faces.
struct PushedThrough {
  Mesh ellipsoid = makePrimitive(parsePrimitiveSpec("ellipsoid"));
  SphericalAtlas atlas{ellipsoid.positions, ellipsoid.normals, ellipsoid.triangles, test::radialSphere(ellipsoid.positions)};
  TargetSurface target{ellipsoid.positions, ellipsoid.triangles, nullptr, 0, 1};
  Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L3"));
  MeshTopology topology{sphere.positions.size(), sphere.triangles};
  LiftedMesh mesh = [&] {
    LiftedMesh out = test::liftedOnto(atlas, test::radialSphere(sphere.positions));
    for (glm::dvec3& z : out.surface)
      if (z.z > 0.3) z.z -= 1.2;
    return out;
  }();
};

}  // namespace

TEST_CASE("crossings looked for among a star's gathered neighbours are those the grid finds, also where it was not gathered for", "[fit][repair]") {
  PushedThrough c;
  StarMover mover(c.atlas, c.topology, c.sphere.triangles, c.target, c.mesh);
  mover.countCrossings(true);
  std::size_t crossings = 0, candidates = 0, different = 0;
  for (std::uint32_t v = 0; v < c.mesh.surface.size(); v += 3) {
    // Places of v: its star's candidates, lifted (as the repairs measure them).
    std::vector<glm::vec3> places;
    std::vector<std::uint32_t> on;
    for (const glm::dvec3& y : mover.starCandidates(v)) {
      const AtlasPoint at = mover.locate(v, y);
      places.push_back(mover.lift(at));
      on.push_back(at.face);
    }
    StarMover::Neighbourhood near;
    mover.gatherAround(v, places, near);
    // And a place it was not gathered for, across the mesh: there the grid must be asked.
    const std::uint32_t across = (v + std::uint32_t(c.mesh.surface.size()) / 2) % std::uint32_t(c.mesh.surface.size());
    places.push_back(glm::vec3(c.mesh.surface[across]));
    on.push_back(c.mesh.at[across].face);
    for (std::size_t i = 0; i < places.size(); ++i) {
      StarMover::Defects byGrid, byNeighbourhood;
      const double a = mover.badnessAround(v, places[i], on[i], 0.0, &byGrid);
      const double b = mover.badnessAround(v, places[i], on[i], 0.0, &byNeighbourhood, &near);
      crossings += byGrid.crossings;
      ++candidates;
      different += a != b || byGrid.crossings != byNeighbourhood.crossings;
    }
  }
  INFO(candidates << " candidates");
  CHECK(crossings > 100);
  CHECK(different == 0);
}

TEST_CASE("crossing counts taken from several threads at once are those taken one at a time", "[fit][repair]") {
  PushedThrough c;
  StarMover mover(c.atlas, c.topology, c.sphere.triangles, c.target, c.mesh);
  mover.countCrossings(true);
  const std::size_t n = c.mesh.surface.size();
  std::vector<StarMover::Defects> oneAtATime(n), sideBySide(n);
  for (std::uint32_t v = 0; v < n; ++v) mover.badnessAround(v, glm::vec3(c.mesh.surface[v]), c.mesh.at[v].face, 0.0, &oneAtATime[v]);
  tbb::parallel_for(std::uint32_t(0), std::uint32_t(n), [&](std::uint32_t v) {
    mover.badnessAround(v, glm::vec3(c.mesh.surface[v]), c.mesh.at[v].face, 0.0, &sideBySide[v]);
  });
  std::size_t crossings = 0, different = 0;
  for (std::size_t v = 0; v < n; ++v) {
    crossings += oneAtATime[v].crossings;
    different += oneAtATime[v].crossings != sideBySide[v].crossings || oneAtATime[v].flipped != sideBySide[v].flipped;
  }
  CHECK(crossings > 100);
  CHECK(different == 0);
}

TEST_CASE("a flip repair handed what the last one left measures the same faces as one that measures all", "[fit][repair]") {
  test::CoarseLift c("cow");
  const auto& triangles = c.sphere.triangles;
  auto repair = [&](LiftedMesh& mesh, FlipRepairMemo* memo, int rounds) {
    return repairFlips(c.atlas, c.topology, triangles, c.target, {}, mesh, rounds, RepairMoves::onSphere, nullptr,
                       RetriedStars::skipUnchanged, memo);
  };
  FlipRepairMemo memo;
  LiftedMesh mesh = c.start;
  const FlipRepairResult first = repair(mesh, &memo, 1);
  REQUIRE(first.flippedAfter + first.intersectingAfter > 0);
  // The memo holds what the mesh has now.
  std::vector<glm::vec3> positions;
  for (const glm::dvec3& z : mesh.surface) positions.emplace_back(z);
  CHECK(memo.positions == positions);
  CHECK(memo.flipped == flippedOrDegenerateFaces(triangles, mesh, c.target));
  CHECK(memo.crossing == findSelfIntersections(TriangleScene(positions, triangles)));

  // Moves the memo has not seen: every seventh vertex back to where the lift put it.
  std::size_t movedBack = 0;
  for (std::size_t v = 0; v < mesh.sphere.size(); v += 7)
    if (mesh.sphere[v] != c.start.sphere[v]) {
      mesh.sphere[v] = c.start.sphere[v], mesh.at[v] = c.start.at[v], mesh.surface[v] = c.start.surface[v];
      mesh.normal[v] = c.start.normal[v];
      ++movedBack;
    }
  REQUIRE(movedBack > 0);
  LiftedMesh fresh = mesh;
  const FlipRepairResult withMemo = repair(mesh, &memo, tuning::kFlipRepairRounds);
  const FlipRepairResult measuringAll = repair(fresh, nullptr, tuning::kFlipRepairRounds);
  INFO("flipped " << measuringAll.flippedBefore << " -> " << measuringAll.flippedAfter << ", crossing "
                  << measuringAll.intersectingBefore << " -> " << measuringAll.intersectingAfter);
  CHECK(withMemo.flippedBefore == measuringAll.flippedBefore);
  CHECK(withMemo.intersectingBefore == measuringAll.intersectingBefore);
  CHECK(withMemo.remaining == measuringAll.remaining);
  CHECK(withMemo.moves == measuringAll.moves);
  CHECK(mesh.surface == fresh.surface);
}
