#include "fit/coverage_repair.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "core/stopwatch.h"
#include "core/tuning.h"
#include "fit/star_mover.h"
#include "geometry/surface_sampling.h"
#include "geometry/triangle_geometry.h"
#include "geometry/triangle_scene.h"

namespace sdm {
namespace {

using glm::dvec3;

double orientation(const dvec3& a, const dvec3& b, const dvec3& c) { return glm::dot(a, glm::cross(b, c)); }

// Target samples, where they lie on the target's sphere, and which template face's spherical
// triangle holds each: the part of the target that face stands for.
// The target's vertices (the tips of thin parts are often vertices) and random points.
// A stream of its own: `sdm eval` samples the target with the fit's seed, and the repair must
// not be tuned to the very points the evaluation then measures.
std::vector<glm::vec3> coverageSamples(const TargetSurface& target, std::size_t randomCount, std::uint64_t seed) {
  constexpr std::uint64_t kStream = 0x9e3779b97f4a7c15ull;
  std::vector<glm::vec3> samples(target.positions().begin(), target.positions().end());
  const auto random = sampleSurface(target.positions(), target.triangles(), randomCount, seed ^ kStream);
  samples.insert(samples.end(), random.begin(), random.end());
  return samples;
}

// Target samples, where they lie on the target's sphere, and which template face's spherical
// triangle holds each: the part of the target that face stands for.
class SampleAssignment {
 public:
  SampleAssignment(const SphericalAtlas& atlas, const TargetSurface& target, std::span<const glm::uvec3> triangles,
                   const LiftedMesh& mesh, std::vector<glm::vec3> samples)
      : triangles_(triangles), mesh_(mesh), samples_(std::move(samples)) {
    sphere_.resize(samples_.size());
    tbb::parallel_for(std::size_t(0), samples_.size(), [&](std::size_t s) {
      const TargetPoint p = target.closest(samples_[s]);
      sphere_[s] = atlas.toSphere(p.face, dvec3(p.bary));
    });
    std::vector<glm::vec3> onSphere(mesh.sphere.begin(), mesh.sphere.end());
    const TriangleScene sphereScene(onSphere, triangles);
    std::vector<std::uint32_t> face(samples_.size());
    tbb::parallel_for(std::size_t(0), samples_.size(), [&](std::size_t s) {
      const RayHit hit = sphereScene.intersect(glm::vec3(0.0f), glm::vec3(sphere_[s]), 0.0f, 4.0f);
      face[s] = hit.valid ? hit.face : sphereScene.closestPoint(glm::vec3(sphere_[s])).face;
    });
    samplesOf_.resize(triangles.size());
    for (std::uint32_t s = 0; s < samples_.size(); ++s) samplesOf_[face[s]].push_back(s);
  }

  std::span<const glm::vec3> points() const { return samples_; }
  const glm::vec3& point(std::uint32_t s) const { return samples_[s]; }
  const dvec3& sphere(std::uint32_t s) const { return sphere_[s]; }
  std::span<const std::uint32_t> samplesOf(std::uint32_t face) const { return samplesOf_[face]; }

  /// After a vertex moved: its star covers the same part of the sphere, but its faces share it
  /// out anew.
  void reassign(std::span<const std::uint32_t> star) {
    gathered_.clear();
    for (std::uint32_t f : star) {
      gathered_.insert(gathered_.end(), samplesOf_[f].begin(), samplesOf_[f].end());
      samplesOf_[f].clear();
    }
    for (std::uint32_t s : gathered_) {
      std::uint32_t best = star.front();
      double bestInside = -std::numeric_limits<double>::infinity();
      for (std::uint32_t f : star) {
        const glm::uvec3 t = triangles_[f];
        const dvec3 a = mesh_.sphere[t.x], b = mesh_.sphere[t.y], c = mesh_.sphere[t.z];
        const double inside = std::min({orientation(sphere_[s], b, c), orientation(a, sphere_[s], c), orientation(a, b, sphere_[s])});
        if (inside > bestInside) bestInside = inside, best = f;
      }
      samplesOf_[best].push_back(s);
    }
  }

 private:
  std::span<const glm::uvec3> triangles_;
  const LiftedMesh& mesh_;
  std::vector<glm::vec3> samples_;
  std::vector<dvec3> sphere_;
  std::vector<std::vector<std::uint32_t>> samplesOf_;
  std::vector<std::uint32_t> gathered_;
};

// The points of a face where its distance to the target is measured: its centre and three
// points halfway from there to the corners.
constexpr int kFacePoints = 4;
constexpr glm::vec3 kFaceBary[kFacePoints] = {{1.0f / 3, 1.0f / 3, 1.0f / 3}, {2.0f / 3, 1.0f / 6, 1.0f / 6},
                                              {1.0f / 6, 2.0f / 3, 1.0f / 6}, {1.0f / 6, 1.0f / 6, 2.0f / 3}};


// A face of the lifted mesh: its corners, the target faces they lie on, and per face point the
// target face last found nearest to it (updated by faceExcess; kNoFace before the first search).
constexpr std::uint32_t kNoFace = std::numeric_limits<std::uint32_t>::max();
struct LiftedFace {
  glm::vec3 corner[3];
  std::uint32_t targetFace[3];
  std::uint32_t* lastNearest;  // kFacePoints entries
};

// The least distance from p to a few target faces likely near it: the one last found nearest to
// this face point, and those under the face's corners. An upper bound of p's distance to the
// target that needs no search. It stops at the first face nearer than `reach`: the caller needs
// to know no more there, and the last nearest face, tried first, most often is.
float distanceToLikelyFaces(const glm::vec3& p, const LiftedFace& face, std::uint32_t lastNearest, const TargetSurface& target,
                            float reach) {
  std::uint32_t likely[4];
  std::size_t count = 0;
  if (lastNearest != kNoFace) likely[count++] = lastNearest;
  for (std::uint32_t f : face.targetFace)
    if (std::find(likely, likely + count, f) == likely + count) likely[count++] = f;
  return target.distanceToFaces(p, std::span<const std::uint32_t>(likely, count), reach);
}

// A face's area times how far its points stay off the target beyond `reach` (at most `cap`), plus
// the far points' excess beyond `far.reach`.
// The corners lie on the target (they are lifted), so a point is no farther from it than from the
// target faces under its corners: those are tried first, and bound the search ball.
// Far points: beyond `reach`, a face point weighs at least `share` of area, whatever its face's
// size. The max distance of a fit is one point's, most often on a sliver that spans a gap of the
// target: weighed by its own small area, such a face would hardly count.
struct FarPoints {
  double reach = std::numeric_limits<double>::infinity();
  double share = 0.0;
};

double faceExcess(const LiftedFace& face, const TargetSurface& target, double reach, double cap, const FarPoints& far = {}) {
  const glm::vec3 &a = face.corner[0], &b = face.corner[1], &c = face.corner[2];
  const double share = 0.5 * double(glm::length(glm::cross(b - a, c - a))) / kFacePoints;
  double sum = 0.0;
  for (int k = 0; k < kFacePoints; ++k) {
    const glm::vec3& w = kFaceBary[k];
    const glm::vec3 p = w.x * a + w.y * b + w.z * c;
    // Most points are within the reach, where the distance does not matter: any face that near
    // ends the search (the likely faces are tried before any search).
    // Candidates of one star are measured side by side: the memo is read and written relaxed (any
    // entry is only a hint, and the result does not depend on it).
    std::atomic_ref<std::uint32_t> lastNearest(face.lastNearest[k]);
    const float likely = distanceToLikelyFaces(p, face, lastNearest.load(std::memory_order_relaxed), target, float(reach));
    if (likely < float(reach)) continue;
    // A miss (rounding) falls back to the cap.
    SurfaceHit hit = target.scene().closestUnlessCloserThan(p, float(reach), std::min(float(cap), TriangleScene::radiusReaching(likely)));
    if (!hit.valid) hit = target.scene().closestPoint(p, float(cap));
    if (hit.valid) lastNearest.store(hit.face, std::memory_order_relaxed);
    const float d = hit.distance;
    if (d > float(reach)) sum += share * (std::min(double(d), cap) - reach);
    if (d > float(far.reach)) sum += far.share * (std::min(double(d), cap) - far.reach);
  }
  return sum;
}

// How far the faces of one star are from the part of the target they stand for, both ways: the
// summed excess over `reach` of its samples' distance to the nearest of its faces (each sample
// standing for an equal share of the target's area), and the excess over `faceReach` of its
// faces' distance to the target (weighted by their area).
class StarCoverage {
 public:
  StarCoverage(const SampleAssignment& samples, const TargetSurface& target, const MeshTopology& topology,
               std::span<const glm::uvec3> triangles, const LiftedMesh& mesh, double reach, double faceReach,
               const FarPoints& far, std::span<std::uint32_t> lastNearest)
      : samples_(samples), target_(target), topology_(topology), triangles_(triangles), mesh_(mesh), lastNearest_(lastNearest), reach_(reach),
        faceReach_(faceReach), cap_(tuning::kCoverageDistanceCapShare * target.diagonal()),
        sampleArea_(double(target.area()) / double(std::max<std::size_t>(samples.points().size(), 1))),
        far_(far) {}

  /// Gathers v's samples.
  void gather(std::uint32_t v) {
    v_ = v;
    star_.clear();
    ownSlot_.clear();
    const auto faces = topology_.faces(v);
    for (std::uint32_t i = 0; i < faces.size(); ++i)
      for (std::uint32_t s : samples_.samplesOf(faces[i])) star_.push_back(s), ownSlot_.push_back(i);
  }
  std::span<const std::uint32_t> samples() const { return star_; }

  /// The star's cost with v at `moved`, which lies on target face `movedOn`; stops at `bound`.
  double cost(const glm::vec3& moved, std::uint32_t movedOn, double bound = std::numeric_limits<double>::infinity()) const {
    const auto faces = topology_.faces(v_);
    // The star's faces with v at `moved`, in the order of `faces` (candidates are measured side by
    // side: one list per thread).
    thread_local std::vector<LiftedFace> star;
    star.resize(faces.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      LiftedFace& face = star[i];
      face.lastNearest = &lastNearest_[kFacePoints * std::size_t(faces[i])];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t u = triangles_[faces[i]][k];
        face.corner[k] = corner(u, moved);
        face.targetFace[k] = u == v_ ? movedOn : mesh_.at[u].face;
      }
      if ((sum += faceExcess(face, target_, faceReach_, cap_, far_)) >= bound) return sum;
    }
    const float reach2 = float(reach_ * reach_);
    const auto squaredTo = [](const glm::vec3& p, const LiftedFace& face) {
      return closestPointOnTriangle(p, face.corner[0], face.corner[1], face.corner[2]).distanceSquared;
    };
    for (std::size_t i = 0; i < star_.size(); ++i) {
      const glm::vec3& p = samples_.point(star_[i]);
      // The face that holds the sample on the sphere is most often its nearest: tried first.
      float best = squaredTo(p, star[ownSlot_[i]]);
      for (std::size_t k = 0; k < faces.size() && best > reach2; ++k) best = std::min(best, squaredTo(p, star[k]));
      if (best > reach2 && (sum += sampleArea_ * (std::sqrt(double(best)) - reach_)) >= bound) return sum;
    }
    return sum;
  }

  /// The distance of one sample to the star with v at `moved`.
  double distance(std::uint32_t s, const glm::vec3& moved) const {
    float best = std::numeric_limits<float>::infinity();
    for (std::uint32_t f : topology_.faces(v_)) {
      const glm::uvec3 t = triangles_[f];
      best = std::min(best, closestPointOnTriangle(samples_.point(s), corner(t.x, moved), corner(t.y, moved), corner(t.z, moved)).distanceSquared);
    }
    return std::sqrt(double(best));
  }

 private:
  glm::vec3 corner(std::uint32_t u, const glm::vec3& moved) const { return u == v_ ? moved : glm::vec3(mesh_.surface[u]); }

  const SampleAssignment& samples_;
  const TargetSurface& target_;
  const MeshTopology& topology_;
  std::span<const glm::uvec3> triangles_;
  const LiftedMesh& mesh_;
  std::span<std::uint32_t> lastNearest_;  // LiftedFace::lastNearest of every face
  double reach_, faceReach_, cap_, sampleArea_;
  FarPoints far_;
  std::uint32_t v_ = 0;
  std::vector<std::uint32_t> star_;
  std::vector<std::uint32_t> ownSlot_;  // per gathered sample, the star face that holds it (its place in faces(v))
};

// Candidates: the star's usual points, and points toward the star's farthest samples.
std::vector<dvec3> candidatesFor(const StarMover& mover, const StarCoverage& coverage, const SampleAssignment& samples,
                                 const LiftedMesh& mesh, std::uint32_t v) {
  std::vector<dvec3> candidates = mover.starCandidates(v, tuning::kCoverageStarDepths);
  std::vector<std::pair<double, std::uint32_t>> far;
  const glm::vec3 here(mesh.surface[v]);
  for (std::uint32_t s : coverage.samples()) far.push_back({coverage.distance(s, here), s});
  const std::size_t keep = std::min<std::size_t>(far.size(), 4);
  std::partial_sort(far.begin(), far.begin() + keep, far.end(), std::greater<>());
  const dvec3 from = mesh.sphere[v];
  for (std::size_t i = 0; i < keep; ++i)
    for (double t : {0.35, 0.7, 1.0}) candidates.push_back(glm::normalize((1.0 - t) * from + t * samples.sphere(far[i].second)));
  return candidates;
}

// The best candidate that brings the star closer to its samples and leaves its faces no worse.
bool improve(StarMover& mover, StarCoverage& coverage, SampleAssignment& samples, const LiftedMesh& mesh,
             const MeshTopology& topology, std::uint32_t v) {
  coverage.gather(v);
  const glm::vec3 here(mesh.surface[v]);
  const double current = coverage.cost(here, mesh.at[v].face);
  if (current <= 0.0) return false;
  struct Trial {
    double cost;
    dvec3 sphere;
    AtlasPoint at;
  };
  // Each candidate is measured on its own (they read the mesh as it is), side by side.
  const std::vector<dvec3> candidates = candidatesFor(mover, coverage, samples, mesh, v);
  std::vector<std::optional<Trial>> measured(candidates.size());
  tbb::parallel_for(std::size_t(0), candidates.size(), [&](std::size_t i) {
    const dvec3& y = candidates[i];
    if (!mover.positiveAround(v, y)) return;
    const AtlasPoint at = mover.locate(v, y);
    const double cost = coverage.cost(mover.lift(at), at.face, current);
    if (cost < current * (1.0 - 1e-6)) measured[i] = Trial{cost, y, at};
  });
  std::vector<Trial> trials;
  for (const std::optional<Trial>& trial : measured)
    if (trial) trials.push_back(*trial);
  if (trials.empty()) return false;
  std::stable_sort(trials.begin(), trials.end(), [](const Trial& a, const Trial& b) { return a.cost < b.cost; });
  // No worse in the flip repair's measure, and no face more that `sdm eval` counts.
  // The faces that may cross the star's, gathered for where it is and the first trial (most often
  // the one kept).
  const glm::vec3 places[2] = {here, mover.lift(trials.front().at)};
  StarMover::Neighbourhood near;
  mover.gatherAround(v, places, near);
  StarMover::Defects defects, moved;
  const double badness = mover.badnessAround(v, here, mesh.at[v].face, 0.0, &defects, &near) + 1e-9;
  for (const Trial& trial : trials)
    if (mover.badnessAround(v, mover.lift(trial.at), trial.at.face, 0.0, &moved, &near) <= badness && moved.noWorseThan(defects)) {
      mover.moveTo(v, trial.sphere, trial.at);
      samples.reassign(topology.faces(v));
      return true;
    }
  return false;
}

}  // namespace

CoverageRepairResult repairCoverage(const SphericalAtlas& atlas, const MeshTopology& topology,
                                    std::span<const glm::uvec3> triangles, const TargetSurface& target,
                                    std::span<const std::uint8_t> fixed, LiftedMesh& mesh,
                                    const CoverageRepairOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  CoverageRepairResult result;
  if (options.rounds <= 0 || target.isPointCloud()) return result;
  std::vector<glm::vec3> points = coverageSamples(target, std::size_t(options.samplesPerFace * double(triangles.size())), options.seed);
  result.samples = points.size();
  const double reach = options.reachFraction * target.diagonal();
  const double faceReach = options.faceReachFraction * target.diagonal();
  std::vector<glm::vec3> positions(mesh.surface.size());
  auto current = [&] {
    for (std::size_t v = 0; v < positions.size(); ++v) positions[v] = glm::vec3(mesh.surface[v]);
    return std::span<const glm::vec3>(positions);
  };
  TriangleScene scene(current(), triangles);
  auto uncovered = [&](const glm::vec3& p) { return !scene.anyCloserThan(p, float(reach)); };
  auto countUncovered = [&](std::span<const glm::vec3> of) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, of.size()), std::size_t(0),
        [&](const tbb::blocked_range<std::size_t>& r, std::size_t sum) {
          for (std::size_t s = r.begin(); s < r.end(); ++s) sum += uncovered(of[s]);
          return sum;
        },
        std::plus<>());
  };
  // Which template faces lie off the target themselves, or stand for samples beyond the reach of
  // the whole fit (in a far-point pass: which have a point beyond the far reach); `faces` are the
  // ones to look at again.
  const FarPoints farPoints = options.farPoints ? FarPoints{options.farReachFraction * target.diagonal(),
                                                            options.farPointFaceAreas * double(target.area()) /
                                                                double(std::max<std::size_t>(triangles.size(), 1)) / kFacePoints}
                                                : FarPoints{};
  const double offTargetReach = options.farPoints ? farPoints.reach : faceReach;
  std::vector<std::uint8_t> far(triangles.size(), 0);
  std::vector<std::uint32_t> lastNearest(kFacePoints * triangles.size(), kNoFace);
  auto markOffTarget = [&](std::span<const std::uint32_t> faces) {
    tbb::parallel_for(std::size_t(0), faces.size(), [&](std::size_t i) {
      const glm::uvec3 t = triangles[faces[i]];
      const LiftedFace face{{positions[t.x], positions[t.y], positions[t.z]},
                            {mesh.at[t.x].face, mesh.at[t.y].face, mesh.at[t.z].face},
                            &lastNearest[kFacePoints * std::size_t(faces[i])]};
      far[faces[i]] = faceExcess(face, target, offTargetReach, tuning::kCoverageDistanceCapShare * target.diagonal()) > 0.0;
    });
  };
  auto countFar = [&] { return std::size_t(std::count(far.begin(), far.end(), std::uint8_t(1))); };
  // Faces whose corners are all fixed cannot change: not looked at.
  std::vector<std::uint32_t> movable;
  for (std::uint32_t f = 0; f < triangles.size(); ++f) {
    const glm::uvec3 t = triangles[f];
    if (fixed.empty() || !fixed[t.x] || !fixed[t.y] || !fixed[t.z]) movable.push_back(f);
  }
  markOffTarget(movable);
  // A far-point pass counts its far faces; a coverage pass, its samples beyond the reach.
  if (options.farPoints)
    result.farFacesBefore = result.farFacesAfter = countFar();
  else
    result.uncoveredBefore = result.uncoveredAfter = countUncovered(points);
  // Nothing to repair: the samples need no place on the sphere (most of this stage's cost).
  if (result.uncoveredBefore == 0 && countFar() == 0) {
    result.seconds = secondsSince(started);
    return result;
  }
  SampleAssignment samples(atlas, target, triangles, mesh, std::move(points));
  auto markUncoveredSamples = [&](std::span<const std::uint32_t> faces) {
    if (options.farPoints) return;
    tbb::parallel_for(std::size_t(0), faces.size(), [&](std::size_t i) {
      for (std::uint32_t s : samples.samplesOf(faces[i])) far[faces[i]] = far[faces[i]] || uncovered(samples.point(s));
    });
  };
  markUncoveredSamples(movable);
  StarMover mover(atlas, topology, triangles, target, mesh);
  StarCoverage coverage(samples, target, topology, triangles, mesh, reach, faceReach, farPoints, lastNearest);
  // A vertex that found no better place is tried again only once a neighbour has moved (its
  // star's cost depends on nothing else).
  std::vector<std::uint8_t> unsettled(mesh.sphere.size(), 1);
  mover.countCrossings(true);
  for (; result.rounds < options.rounds; ++result.rounds) {
    if (options.progress) options.progress->step("coverage repair", double(result.rounds) / double(options.rounds));
    // The vertices of far faces and their neighbours, ascending.
    std::vector<std::uint32_t> vertices;
    for (std::uint32_t f = 0; f < triangles.size(); ++f)
      if (far[f])
        for (int k = 0; k < 3; ++k) {
          vertices.push_back(triangles[f][k]);
          for (std::uint32_t u : topology.ring(triangles[f][k])) vertices.push_back(u);
        }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    std::vector<std::uint32_t> touched;
    for (std::uint32_t v : vertices) {
      if ((!fixed.empty() && fixed[v]) || !unsettled[v]) continue;
      if (improve(mover, coverage, samples, mesh, topology, v)) {
        ++result.moves;
        for (std::uint32_t u : topology.ring(v)) unsettled[u] = 1;
        for (std::uint32_t f : topology.faces(v)) touched.push_back(f);
      } else {
        unsettled[v] = 0;
      }
    }
    if (touched.empty()) break;
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    scene.updatePositions(current());
    markOffTarget(touched);
    markUncoveredSamples(touched);
  }
  if (result.moves > 0 && options.farPoints) {
    markOffTarget(movable);
    result.farFacesAfter = countFar();
  } else if (result.moves > 0) {
    result.uncoveredAfter = countUncovered(samples.points());
  }
  if (options.progress && result.rounds > 0) options.progress->done("coverage repair");
  result.seconds = secondsSince(started);
  return result;
}

}  // namespace sdm
