#include "fit/fold_free_finish.h"

#include <Eigen/Dense>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <random>
#include <utility>

#include "param/star_shape.h"
#include "fit/coverage_repair.h"
#include "fit/flip_repair.h"
#include "fit/local_refinement.h"
#include "param/lifted_relaxation.h"
#include "param/progressive_embedding.h"
#include "param/sphere_learning.h"
#include "param/sphere_embedding.h"

namespace sdm {
namespace {

using glm::dvec3;
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

glm::vec3 areaCentroid(std::span<const glm::vec3> p, std::span<const glm::uvec3> triangles) {
  glm::dvec3 sum(0.0);
  double total = 0.0;
  for (const glm::uvec3& t : triangles) {
    const double a = 0.5 * glm::length(glm::cross(glm::dvec3(p[t.y] - p[t.x]), glm::dvec3(p[t.z] - p[t.x])));
    sum += a * glm::dvec3(p[t.x] + p[t.y] + p[t.z]) / 3.0;
    total += a;
  }
  return glm::vec3(total > 0.0 ? sum / total : glm::dvec3(0.0));
}

// How unevenly the radial projection spreads a surface's area over the sphere: the ratio of the
// 95th to the 5th area-weighted percentile of (share of the sphere) / (share of the surface) per
// face. 1 for a sphere; about 4 for a capped cylinder, whose caps shrink to small polar caps.
double radialAreaSpread(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                        std::span<const dvec3> sphere) {
  std::vector<std::pair<double, double>> ratioAndArea(triangles.size());
  double surfaceTotal = 0.0, sphereTotal = 0.0;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const glm::uvec3 t = triangles[f];
    const double surface = 0.5 * glm::length(glm::cross(dvec3(positions[t.y] - positions[t.x]), dvec3(positions[t.z] - positions[t.x])));
    const double onSphere = 0.5 * glm::length(glm::cross(sphere[t.y] - sphere[t.x], sphere[t.z] - sphere[t.x]));
    ratioAndArea[f] = {onSphere / std::max(surface, 1e-300), surface};
    surfaceTotal += surface;
    sphereTotal += onSphere;
  }
  if (!(surfaceTotal > 0.0) || !(sphereTotal > 0.0)) return std::numeric_limits<double>::infinity();
  std::sort(ratioAndArea.begin(), ratioAndArea.end());
  auto percentile = [&](double q) {
    double covered = 0.0;
    for (const auto& [ratio, area] : ratioAndArea)
      if ((covered += area) >= q * surfaceTotal) return ratio;
    return ratioAndArea.back().first;
  };
  return percentile(0.95) / std::max(percentile(0.05), 1e-300);
}

// Radial projection is kept while it spreads area at most this unevenly: beyond it the relaxation
// cannot move enough vertices onto the parts the projection shrinks (a cylinder's caps).
constexpr double kRadialAreaSpread = 2.0;

// The target's sphere map keeps area well, so that every part of the target, thin ones too, gets
// its share of the sphere and so of the template's vertices (the feature density then adds more
// where the target is thinner than the faces). Not to the last: with 30 instead, the map of
// bunny00 keeps its ears' area by stretching faces at their rims 30 times, and fits of sphere L5
// leave a flipped face there (docs/results.md).
constexpr double kTargetMapLambda = 10.0;

// A surface's sphere map: radial projection when that is one-to-one (star-shaped about its
// centroid) and spreads area nearly evenly, else the progressive embedding with area weight
// `lambda`.
std::vector<dvec3> sphereMapOf(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles, double lambda,
                               bool& radial, ProgressSink& progress) {
  const glm::vec3 centre = areaCentroid(positions, triangles);
  radial = isStarShaped(positions, triangles, centre);
  if (radial) {
    std::vector<dvec3> sphere(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) sphere[i] = glm::normalize(dvec3(positions[i] - centre));
    if (countInvertedOnSphere(sphere, triangles) == 0 && radialAreaSpread(positions, triangles, sphere) <= kRadialAreaSpread)
      return sphere;
    radial = false;
  }
  SphereMapOptions options;
  options.lambda = lambda;
  // Full-resolution sweeps bring the map nearer its energy's minimum (the target's: nearer area
  // preservation, which the fit needs at thin parts); small meshes can afford many (about a
  // million vertex moves in all).
  options.finalSweeps = int(std::clamp<std::size_t>(1000000 / std::max<std::size_t>(positions.size(), 1), 20, 200));
  return embedOnSphere(positions, triangles, options, progress).positions;
}

// The rotation R maximizing sum w_i (R a_i) . b_i (Kabsch, via SVD); w empty means all 1.
glm::dmat3 bestRotation(std::span<const dvec3> a, std::span<const dvec3> b, std::span<const double> w = {}) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < a.size(); ++i)
    h += (w.empty() ? 1.0 : w[i]) * Eigen::Vector3d(a[i].x, a[i].y, a[i].z) * Eigen::Vector3d(b[i].x, b[i].y, b[i].z).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  glm::dmat3 out;
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) out[c][row] = r(row, c);
  return out;
}

// The turn tilted by kRetryTilt degrees about an axis drawn from (seed, attempt): another start
// for a retry, still close to the learned correspondences.
constexpr double kRetryTilt = 8.0;
glm::dmat3 tilted(const glm::dmat3& turn, std::uint64_t seed, int attempt) {
  std::mt19937_64 random(seed * 0x9e3779b97f4a7c15ull + std::uint64_t(attempt));
  std::normal_distribution<double> gauss;
  dvec3 axis(gauss(random), gauss(random), gauss(random));
  axis = glm::length(axis) > 0.0 ? glm::normalize(axis) : dvec3(0.0, 0.0, 1.0);
  const double angle = kRetryTilt * 3.14159265358979323846 / 180.0, c = std::cos(angle), s = std::sin(angle);
  // Rodrigues: R = c I + s [axis]x + (1 - c) axis axis^T (column-major).
  glm::dmat3 r(c);
  r += (1.0 - c) * glm::outerProduct(axis, axis);
  r[1][0] -= s * axis.z, r[2][0] += s * axis.y;
  r[0][1] += s * axis.z, r[2][1] -= s * axis.x;
  r[0][2] -= s * axis.y, r[1][2] += s * axis.x;
  return r * turn;
}

}  // namespace

TargetSphereMap targetSphereMap(const TargetSurface& target, ProgressSink& progress) {
  const auto started = Clock::now();
  TargetSphereMap map;
  map.sphere = sphereMapOf(target.positions(), target.triangles(), kTargetMapLambda, map.radial, progress);
  map.seconds = secondsSince(started);
  return map;
}

FinishResult foldFreeFinish(std::span<const glm::vec3> rest, std::span<const glm::uvec3> triangles,
                            const MeshTopology& topology, std::span<const glm::vec3> learned, const TargetSurface& target,
                            std::span<const FinishFeature> features, const FinishOptions& options, ProgressSink& progress) {
  FinishResult result;
  const std::size_t n = rest.size();
  const ControlPoints& control = target.controlPoints();
  const auto finishStarted = Clock::now();
  auto started = finishStarted;
  // The fitter usually has it ready (computed while the learning ran).
  const TargetSphereMap computed = options.targetMap ? TargetSphereMap{} : targetSphereMap(target, progress);
  const TargetSphereMap& map = options.targetMap ? *options.targetMap : computed;
  const SphericalAtlas atlas(target.positions(), target.vertexNormals(), target.triangles(), map.sphere);
  result.report["target_sphere_map"] = {{"method", map.radial ? "radial" : "progressive embedding"},
                                        {"lambda", kTargetMapLambda},
                                        {"seconds", map.seconds},
                                        {"alongside_learning", options.targetMap != nullptr}};
  // The learning's correspondences on the target's sphere.
  started = Clock::now();
  std::vector<dvec3> learnedOnSphere(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
    const TargetPoint p = target.closest(learned[v]);
    learnedOnSphere[v] = atlas.toSphere(p.face, glm::dvec3(p.bary));
  });
  std::vector<double> boost(n, 1.0);
  for (const FinishFeature& f : features) {
    const TargetPoint p = target.closest(f.point);
    learnedOnSphere[f.vertex] = atlas.toSphere(p.face, glm::dvec3(p.bary));
    boost[f.vertex] = 50.0;
  }
  // Reference triangles sized by the wanted vertex density where each face now lies on the target
  // (uniform: all alike; curvature: smaller where the target bends, eq. 19's density).
  auto referenceFor = [&](const LiftedMesh& at) {
    if (options.targetDensity.empty()) return referenceShapes(rest, triangles, target.area());
    std::vector<double> factor(triangles.size());
    auto densityAt = [&](const AtlasPoint& p) {
      const glm::uvec3 t = target.triangles()[p.face];
      return p.bary.x * options.targetDensity[t.x] + p.bary.y * options.targetDensity[t.y] + p.bary.z * options.targetDensity[t.z];
    };
    for (std::size_t f = 0; f < triangles.size(); ++f) {
      const glm::uvec3 t = triangles[f];
      const double d = (densityAt(at.at[t.x]) + densityAt(at.at[t.y]) + densityAt(at.at[t.z])) / 3.0;
      factor[f] = 1.0 / std::max(d, 1e-6);
    }
    return referenceShapes(rest, triangles, target.area(), factor);
  };

  // A valid start: the template's own sphere map, turned to match the learned correspondences. It
  // is made with the relaxation's own area weight, not the target map's: an area-preserving map
  // of a thin template part (a tail) must stretch the faces where it joins the body by a hundred
  // times, which no local relaxation undoes, whereas the fit has no need to keep that part's area.
  bool templateRadial = false;
  const std::vector<dvec3> own = sphereMapOf(rest, triangles, options.lambda, templateRadial, progress);
  result.report["template_sphere_map"] = {{"method", templateRadial ? "radial" : "progressive embedding"},
                                          {"lambda", options.lambda},
                                          {"seconds", secondsSince(started)}};
  // Feature vertices dominate the turn: a consistent set of features is then nearly met at once.
  std::vector<double> turnWeights(n, 1.0);
  for (const FinishFeature& f : features) turnWeights[f.vertex] = double(n);
  const glm::dmat3 rotation = bestRotation(own, learnedOnSphere, turnWeights);
  // The learning on the sphere's inputs, the same for every attempt. Off by default: with an
  // area-keeping target map the turned start is already spread like the control points, and the
  // learning's own distortions cost more than they bring.
  SphereLearningOptions learning;
  learning.selections = std::size_t(options.sphereEta * double(n));
  learning.sigmaStart = options.sphereSigma;
  learning.seed = options.seed;
  std::vector<dvec3> pointsOnSphere;
  std::vector<SphereFeature> sphereFeatures;
  if (learning.selections > 0) {
    pointsOnSphere.resize(control.size());
    tbb::parallel_for(std::size_t(0), control.size(), [&](std::size_t i) {
      const TargetPoint p = target.closest(control.positions[i]);
      pointsOnSphere[i] = atlas.toSphere(p.face, glm::dvec3(p.bary));
    });
    for (const FinishFeature& f : features) sphereFeatures.push_back({f.vertex, learnedOnSphere[f.vertex]});
  }
  // Everything from the turn on is one attempt. When it leaves faces flipped or crossing, it is
  // tried again from the turn tilted a little (`retries` times at most), and the attempt with the
  // fewest is kept: which faces are left at the end turns on small differences (docs/results.md).
  struct Attempt {
    LiftedMesh mesh;
    std::vector<std::uint8_t> pinned;
    ReferenceShapes reference;
    std::size_t bad = 0;  // flipped, degenerate or crossing faces, as the flip repair last counted them
    nlohmann::json report;
  };
  auto attempt = [&](const glm::dmat3& turn) {
    Attempt out;
    nlohmann::json& report = out.report;
    LiftedMesh& mesh = out.mesh;
    mesh.sphere.resize(n);
    for (std::size_t v = 0; v < n; ++v) mesh.sphere[v] = glm::normalize(turn * own[v]);

    // The learning again, on the sphere, where every move keeps the faces positive: it carries the
    // template's vertices to where the target's control points are.
    const SphereLearningResult learned2 =
        learning.selections > 0 ? learnOnSphere(topology, triangles, mesh.sphere, pointsOnSphere, options.selectionWeights,
                                                sphereFeatures, learning, progress)
                                : SphereLearningResult{};
    report["sphere_learning"] = {{"selections", learned2.selections}, {"moves", learned2.moves},
                                 {"shortened", learned2.shortened}, {"refused", learned2.refused},
                                 {"seconds", learned2.seconds},
                                 {"inverted_on_sphere", countInvertedOnSphere(mesh.sphere, triangles)}};
    mesh.at.resize(n);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) { mesh.at[v] = atlas.locateAnywhere(mesh.sphere[v]); });
    liftAll(atlas, mesh);

    started = Clock::now();
    LiftedRelaxOptions relax;
    relax.lambda = options.lambda;
    // In rounds, so that the reference sizes follow the faces as they move over the target.
    constexpr int kRound = 5;
    LiftedRelaxResult relaxed;
    ReferenceShapes& reference = out.reference;
    for (int done = 0; done < options.sweeps; done += kRound) {
      reference = referenceFor(mesh);
      if (done == 0 && !options.targetDensity.empty()) {
        const auto [lo, hi] = std::minmax_element(reference.area.begin(), reference.area.end());
        report["reference_area_range"] = {*lo, *hi};
      }
      relax.sweeps = std::min(kRound, options.sweeps - done);
      relax.pullSweeps = std::max(0, options.pullSweeps - done);
      const LiftedRelaxResult round = relaxLifted(atlas, topology, triangles, reference, {}, learnedOnSphere, boost, mesh,
                                                  relax, progress);
      relaxed.sweeps += round.sweeps;
      relaxed.seconds += round.seconds;
      relaxed.invertedOnSphere = round.invertedOnSphere;
    }
    // Feature vertices go exactly onto their points on the sphere, as soon as that keeps their
    // faces positive; the others relax around them, harder pulled, until all are there.
    std::vector<std::uint8_t>& pinned = out.pinned;
    pinned.assign(n, 0);
    int featureRounds = 0;
    for (; featureRounds < 20 && !features.empty(); ++featureRounds) {
      bool all = true;
      for (const FinishFeature& f : features) {
        if (pinned[f.vertex]) continue;
        const dvec3 before = mesh.sphere[f.vertex];
        mesh.sphere[f.vertex] = learnedOnSphere[f.vertex];
        bool positive = true;
        for (std::uint32_t face : topology.faces(f.vertex)) {
          const glm::uvec3 t = triangles[face];
          positive = positive && clearlyPositiveOnSphere(mesh.sphere[t.x], mesh.sphere[t.y], mesh.sphere[t.z]);
        }
        if (positive) {
          pinned[f.vertex] = 1;
          mesh.at[f.vertex] = atlas.locateAnywhere(mesh.sphere[f.vertex]);
        } else {
          mesh.sphere[f.vertex] = before;
          all = false;
        }
      }
      if (all) break;
      for (double& b : boost) b = b > 1.0 ? b * 4.0 : b;
      relax.sweeps = kRound;
      relax.pullSweeps = 0;
      relaxLifted(atlas, topology, triangles, reference, pinned, learnedOnSphere, boost, mesh, relax, progress);
    }
    liftAll(atlas, mesh);
    report["feature_rounds"] = featureRounds;
    // Repairs after the lift. Faces still flipped or intersecting: their vertices move on the
    // sphere (faces kept positive) to where the faces around them agree with the target and cross
    // no other. Parts of the target that no face comes near (tips of thin parts) and faces that
    // stand off it: the vertices around them move to close the gap, no face getting more flipped
    // or crossing more. The flip repair then looks again where those moves opened room.
    FlipRepairResult flips;
    bool firstFlipPass = true;
    auto repairFlipsOnce = [&](RepairMoves moves = RepairMoves::onSphere) {
      const FlipRepairResult pass = repairFlips(atlas, topology, triangles, target, pinned, mesh, options.flipRepairRounds, moves);
      if (std::exchange(firstFlipPass, false))
        flips.flippedBefore = pass.flippedBefore, flips.intersectingBefore = pass.intersectingBefore;
      flips.flippedAfter = pass.flippedAfter, flips.intersectingAfter = pass.intersectingAfter;
      flips.remaining = pass.remaining;
      flips.moves += pass.moves, flips.rounds += pass.rounds, flips.seconds += pass.seconds;
    };
    CoverageRepairResult coverage;
    bool firstCoveragePass = true;
    auto repairCoverageOnce = [&](std::span<const std::uint8_t> held) {
      CoverageRepairOptions coverageOptions;
      coverageOptions.rounds = options.coverageRepairRounds;
      coverageOptions.seed = options.seed;
      const CoverageRepairResult pass = repairCoverage(atlas, topology, triangles, target, held, mesh, coverageOptions);
      if (std::exchange(firstCoveragePass, false)) coverage.samples = pass.samples, coverage.uncoveredBefore = pass.uncoveredBefore;
      coverage.uncoveredAfter = pass.uncoveredAfter;
      coverage.moves += pass.moves, coverage.rounds += pass.rounds, coverage.seconds += pass.seconds;
      return pass.moves;
    };
    if (options.flipRepairRounds > 0) repairFlipsOnce();
    if (options.coverageRepairRounds > 0 && repairCoverageOnce(pinned) > 0 && options.flipRepairRounds > 0) repairFlipsOnce();
    // Faces still bad where the template is too coarse for the target: smaller faces around them
    // (local_refinement.h), tried a few ways; a pass is kept only if it leaves fewer bad faces.
    int refinePasses = 0, refineKept = 0;
    std::vector<std::uint8_t> refined(n, 0);  // vertices that kept passes moved
    const auto refineStarted = Clock::now();
    if (options.flipRepairRounds > 0) {
      for (int pass = 0, stale = 0; pass < options.refinePasses && !flips.remaining.empty() && stale < 3; ++pass) {
        const LiftedMesh before = mesh;
        const FlipRepairResult kept = flips;
        LocalRefinement refinement;
        refinement.rings = 3 + 2 * (pass % 3);
        refinement.shrink = 0.25 / double(1 + pass % 2);
        const std::vector<std::uint8_t> region = refineAround(atlas, topology, triangles, referenceFor(mesh), flips.remaining,
                                                              pinned, refinement, relax, mesh, progress);
        repairFlipsOnce();
        ++refinePasses;
        if (flips.flippedAfter + flips.intersectingAfter < kept.flippedAfter + kept.intersectingAfter) {
          ++refineKept, stale = 0;
          for (std::size_t v = 0; v < n; ++v) refined[v] |= region[v];
        } else {
          mesh = before;
          flips.flippedAfter = kept.flippedAfter, flips.intersectingAfter = kept.intersectingAfter;
          flips.remaining = kept.remaining;
          ++stale;
        }
      }
      // Its seconds include the flip repairs it runs (also summed in flip_repair.seconds).
      report["refinement"] = {{"passes", refinePasses}, {"kept", refineKept}, {"seconds", secondsSince(refineStarted)}};
    }
    // The refinement's relaxation may have drawn vertices off tips again: the coverage repair
    // looks again there.
    if (refineKept > 0 && options.coverageRepairRounds > 0) {
      std::vector<std::uint8_t> held(n);
      for (std::size_t v = 0; v < n; ++v) held[v] = !refined[v] || pinned[v];
      if (repairCoverageOnce(held) > 0) repairFlipsOnce();
    }
    // Last, faces the sphere's moves could not mend (a long face across a sharp rim, a sliver
    // along a thin sheet): their vertices may move anywhere on the target near their ring.
    if (options.flipRepairRounds > 0 && !flips.remaining.empty()) {
      const FlipRepairResult kept = flips;
      repairFlipsOnce(RepairMoves::onSurface);
      report["surface_repair"] = {{"flipped_before", kept.flippedAfter}, {"intersecting_before", kept.intersectingAfter},
                                  {"flipped_after", flips.flippedAfter}, {"intersecting_after", flips.intersectingAfter},
                                  {"moves", flips.moves - kept.moves}, {"seconds", flips.seconds - kept.seconds}};
    }
    if (options.coverageRepairRounds > 0)
      report["coverage_repair"] = {{"samples", coverage.samples}, {"uncovered_before", coverage.uncoveredBefore},
                                   {"uncovered_after", coverage.uncoveredAfter}, {"moves", coverage.moves},
                                   {"rounds", coverage.rounds}, {"seconds", coverage.seconds}};
    if (options.flipRepairRounds > 0)
      report["flip_repair"] = {{"flipped_before", flips.flippedBefore}, {"flipped_after", flips.flippedAfter},
                               {"intersecting_before", flips.intersectingBefore},
                               {"intersecting_after", flips.intersectingAfter}, {"moves", flips.moves},
                               {"rounds", flips.rounds}, {"seconds", flips.seconds}};
    progress.done("relaxing");
    report["relax"] = {{"sweeps", relaxed.sweeps},
                       {"inverted_on_sphere", relaxed.invertedOnSphere},
                       {"seconds", relaxed.seconds}};
    out.bad = flips.flippedAfter + flips.intersectingAfter;
    return out;
  };
  Attempt best = attempt(rotation);
  nlohmann::json attempts = nlohmann::json::array({best.bad});
  for (int k = 1; k <= options.retries && best.bad > 0; ++k) {
    Attempt next = attempt(tilted(rotation, options.seed, k));
    attempts.push_back(next.bad);
    if (next.bad < best.bad) best = std::move(next);
  }
  result.report.update(best.report);
  result.report["attempts"] = {{"bad_faces", attempts}, {"retries", options.retries}};
  const LiftedMesh& mesh = best.mesh;
  const std::vector<std::uint8_t>& pinned = best.pinned;

  result.positions.resize(n);
  for (std::size_t v = 0; v < n; ++v) result.positions[v] = glm::vec3(mesh.surface[v]);
  std::size_t forced = 0;
  for (const FinishFeature& f : features) {
    if (pinned[f.vertex]) continue;
    // Constraints come first: a feature that could not be placed without turning a face over
    // is put on its point anyway (the report counts these).
    result.positions[f.vertex] = target.closest(f.point).point;
    ++forced;
  }
  result.report["features_forced"] = forced;
  // On a primitive, the exact surface (the lift lies on its tessellation).
  if (target.isExact())
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) { result.positions[v] = target.closest(result.positions[v]).point; });
  result.report["seconds"] = secondsSince(finishStarted);  // the whole finish, every attempt
  return result;
}

}  // namespace sdm
