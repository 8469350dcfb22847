#include "fit/flip_repair.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>

#include "core/stopwatch.h"
#include "core/tuning.h"
#include "fit/star_mover.h"
#include "fit/unchanged_stars.h"
#include "geometry/self_intersection.h"
#include "geometry/triangle_scene.h"

namespace sdm {
namespace {

using glm::dvec3;

// v's badness where it is, its crossings looked for among the faces gathered around its star
// once (one grid query instead of one per face; the same faces are found).
double badnessWhereItIs(const StarMover& mover, const LiftedMesh& mesh, std::uint32_t v,
                        StarMover::Defects* defects = nullptr) {
  const glm::vec3 here(mesh.surface[v]);
  thread_local StarMover::Neighbourhood near;
  mover.gatherAround(v, std::span(&here, 1), near);
  return mover.badnessAround(v, here, mesh.at[v].face, std::numeric_limits<double>::infinity(), defects, &near);
}

// Tries the star's candidate points; keeps the first of the best that lowers the badness of v's
// faces and keeps them positive on the sphere. The candidates are measured side by side, each
// against the badness now (below it, the measure is exact), and then compared in their order.
// `read`: the box of every place the try looked at (v, its ring, the candidates, and where v
// went): a move outside it cannot change the try's outcome.
bool improve(StarMover& mover, const LiftedMesh& mesh, const MeshTopology& topology, std::uint32_t v, OutwardBox& read) {
  read = OutwardBox{};
  read.add(mesh.surface[v]);
  for (std::uint32_t u : topology.ring(v)) read.add(mesh.surface[u]);
  const double current = badnessWhereItIs(mover, mesh, v);
  if (current <= 0.0) return false;
  const std::vector<dvec3> candidates = mover.starCandidates(v);
  std::vector<std::uint8_t> positive(candidates.size(), 0);
  std::vector<AtlasPoint> at(candidates.size());
  std::vector<glm::vec3> lifted(candidates.size());
  tbb::parallel_for(std::size_t(0), candidates.size(), [&](std::size_t i) {
    if (!(positive[i] = mover.positiveAround(v, candidates[i]))) return;
    at[i] = mover.locate(v, candidates[i]);
    lifted[i] = mover.lift(at[i]);
  });
  std::vector<glm::vec3> places;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (positive[i]) places.push_back(lifted[i]);
  StarMover::Neighbourhood near;
  mover.gatherAround(v, places, near);
  read.add(near.box);
  std::vector<double> badness(candidates.size(), current);
  tbb::parallel_for(std::size_t(0), candidates.size(), [&](std::size_t i) {
    if (positive[i]) badness[i] = mover.badnessAround(v, lifted[i], at[i].face, current, nullptr, &near);
  });
  double best = current;
  std::size_t chosen = candidates.size();
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (badness[i] < best - 1e-9) best = badness[i], chosen = i;
  if (chosen == candidates.size()) return false;
  mover.moveTo(v, candidates[chosen], at[chosen]);
  read.add(mesh.surface[v]);
  return true;
}

// The same over target points near v's ring, sphere positivity not asked: kept only if no more
// of v's faces are flipped or crossing. `read` as for improve.
bool improveOnSurface(StarMover& mover, const LiftedMesh& mesh, const MeshTopology& topology, std::uint32_t v,
                      OutwardBox& read) {
  read = OutwardBox{};
  read.add(mesh.surface[v]);
  for (std::uint32_t u : topology.ring(v)) read.add(mesh.surface[u]);
  StarMover::Defects now;
  const double current = badnessWhereItIs(mover, mesh, v, &now);
  if (current <= 0.0) return false;
  double best = current;
  AtlasPoint bestAt = mesh.at[v];
  const std::vector<AtlasPoint> candidates = mover.surfaceCandidates(v);
  std::vector<glm::vec3> lifted;
  for (const AtlasPoint& at : candidates) lifted.push_back(mover.lift(at));
  StarMover::Neighbourhood near;
  mover.gatherAround(v, lifted, near);
  read.add(near.box);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const AtlasPoint& at = candidates[i];
    const glm::vec3& p = lifted[i];
    if (mover.badnessAround(v, p, at.face, best, nullptr, &near) >= best - 1e-9) continue;
    StarMover::Defects defects;
    const double badness = mover.badnessAround(v, p, at.face, 0.0, &defects, &near);
    if (badness < best - 1e-9 && defects.noWorseThan(now)) best = badness, bestAt = at;
  }
  if (best >= current) return false;
  mover.moveTo(v, bestAt);
  read.add(mesh.surface[v]);
  return true;
}

}  // namespace

FlipRepairResult repairFlips(const SphericalAtlas& atlas, const MeshTopology& topology, std::span<const glm::uvec3> triangles,
                             const TargetSurface& target, std::span<const std::uint8_t> fixed, LiftedMesh& mesh, int rounds,
                             RepairMoves moves, ProgressSink* progress, RetriedStars skip, FlipRepairMemo* memo) {
  const auto started = std::chrono::steady_clock::now();
  FlipRepairResult result;
  StarMover mover(atlas, topology, triangles, target, mesh);
  std::vector<glm::vec3> positions(mesh.surface.size());
  auto current = [&] {
    for (std::size_t v = 0; v < positions.size(); ++v) positions[v] = glm::vec3(mesh.surface[v]);
    return std::span<const glm::vec3>(positions);
  };
  TriangleScene scene(current(), triangles);
  std::vector<std::uint32_t> flipped;
  std::vector<FacePair> crossing;
  // Only faces in `changed` (ascending) can differ from the lists: they are measured again, the
  // rest kept.
  auto remeasure = [&](std::span<const std::uint32_t> changed) {
    std::vector<std::uint8_t> moved(triangles.size(), 0);
    for (std::uint32_t f : changed) moved[f] = 1;
    std::vector<std::uint32_t> stillFlipped;
    for (std::uint32_t f : flipped)
      if (!moved[f]) stillFlipped.push_back(f);
    for (std::uint32_t f : changed) {
      const glm::uvec3 t = triangles[f];
      const std::uint32_t cornerFaces[3] = {mesh.at[t.x].face, mesh.at[t.y].face, mesh.at[t.z].face};
      if (isFlippedOrDegenerate(positions[t.x], positions[t.y], positions[t.z], target, cornerFaces)) stillFlipped.push_back(f);
    }
    std::sort(stillFlipped.begin(), stillFlipped.end());
    flipped = std::move(stillFlipped);
    std::vector<FacePair> stillCrossing;
    for (const FacePair& pair : crossing)
      if (!moved[pair.first] && !moved[pair.second]) stillCrossing.push_back(pair);
    for (const FacePair& pair : findSelfIntersections(scene, changed)) stillCrossing.push_back(pair);
    std::sort(stillCrossing.begin(), stillCrossing.end());
    crossing = std::move(stillCrossing);
  };
  if (memo && memo->positions.size() == positions.size()) {
    flipped = std::move(memo->flipped);
    crossing = std::move(memo->crossing);
    std::vector<std::uint8_t> differs(positions.size(), 0);
    for (std::size_t v = 0; v < positions.size(); ++v)
      differs[v] = positions[v] != memo->positions[v] || mesh.at[v].face != memo->cornerFaces[v];
    std::vector<std::uint32_t> changed;
    for (std::uint32_t f = 0; f < triangles.size(); ++f)
      if (differs[triangles[f].x] || differs[triangles[f].y] || differs[triangles[f].z]) changed.push_back(f);
    remeasure(changed);
  } else {
    flipped = flippedOrDegenerateFaces(triangles, mesh, target);
    crossing = findSelfIntersections(scene);
  }
  result.flippedBefore = flipped.size();
  result.intersectingBefore = crossing.size();
  mover.countCrossings(true);
  UnchangedStars unchanged(mesh.surface.size());
  for (; result.rounds < rounds && !(flipped.empty() && crossing.empty()); ++result.rounds) {
    if (progress) progress->step("flip repair", double(result.rounds) / double(rounds));
    // The vertices of flipped and intersecting faces and their neighbours, in ascending order
    // (deterministic).
    std::vector<std::uint32_t> faces = flipped;
    for (const auto& [f, g] : crossing) faces.push_back(f), faces.push_back(g);
    std::vector<std::uint32_t> vertices;
    for (std::uint32_t f : faces)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = triangles[f][k];
        vertices.push_back(v);
        for (std::uint32_t u : topology.ring(v)) vertices.push_back(u);
      }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    std::vector<std::uint32_t> touched;  // faces of the vertices that moved
    for (std::uint32_t v : vertices) {
      if (!fixed.empty() && fixed[v]) continue;
      if (skip == RetriedStars::skipUnchanged && unchanged.unchanged(v, topology.ring(v))) {
        ++result.passedOver;
        continue;
      }
      OutwardBox read;
      const bool movedNow = moves == RepairMoves::onSphere ? improve(mover, mesh, topology, v, read)
                                                           : improveOnSurface(mover, mesh, topology, v, read);
      if (!movedNow) {
        unchanged.failed(v, read);
        continue;
      }
      unchanged.moved(v, read);
      ++result.moves;
      for (std::uint32_t f : topology.faces(v)) touched.push_back(f);
    }
    if (touched.empty()) break;
    scene.updatePositions(current());
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    remeasure(touched);
  }
  if (memo) {
    const std::span<const glm::vec3> now = current();
    memo->positions.assign(now.begin(), now.end());
    memo->cornerFaces.resize(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v) memo->cornerFaces[v] = mesh.at[v].face;
    memo->flipped = flipped;
    memo->crossing = crossing;
  }
  result.flippedAfter = flipped.size();
  result.intersectingAfter = crossing.size();
  result.remaining = flipped;
  for (const auto& [f, g] : crossing) result.remaining.push_back(f), result.remaining.push_back(g);
  std::sort(result.remaining.begin(), result.remaining.end());
  result.remaining.erase(std::unique(result.remaining.begin(), result.remaining.end()), result.remaining.end());
  if (progress && result.rounds > 0) progress->done("flip repair");
  result.seconds = secondsSince(started);
  return result;
}

}  // namespace sdm
