#include "fit/flip_repair.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <limits>

#include "geometry/self_intersection.h"
#include "geometry/triangle_intersection.h"
#include "geometry/triangle_scene.h"
#include "param/progressive_embedding.h"

namespace sdm {
namespace {

using glm::dvec3;

// Faces should not just pass the test but pass it with room: a face whose normal is within
// about 84 degrees of the target's counts a little, a flipped one at least 1.
constexpr double kMargin = 0.1;

// Twice the area over the longest edge squared: `sdm eval` calls a face degenerate below 1e-6.
// Slivers below kThin count as a little bad, so that no move turns a flipped face into one.
constexpr double kDegenerate = 1e-6, kThin = 1e-3;

double thinness(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::dvec3 da(a), db(b), dc(c);
  const double twiceArea = glm::length(glm::cross(db - da, dc - da));
  const double longest = std::max({glm::length(db - da), glm::length(dc - db), glm::length(da - dc)});
  return longest > 0.0 ? twiceArea / (longest * longest) : 0.0;
}

// How badly a face disagrees with the target, as `sdm eval` measures it on float positions.
double faceBadness(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const TargetSurface& target) {
  const double q = thinness(a, b, c);
  if (!(q > kDegenerate)) return 1.0 + kMargin;
  const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  const TargetPoint closest = target.closest((a + b + c) / 3.0f);
  const double cosine = double(glm::dot(n, closest.normal));
  const double sliver = q < kThin ? 0.5 * (kThin - q) / kThin : 0.0;
  return sliver + (cosine > 0.0 ? std::max(0.0, kMargin - cosine) : 1.0 + kMargin - cosine);
}

// Flipped or degenerate as `sdm eval` counts them.
bool isBad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const TargetSurface& target) {
  if (!(thinness(a, b, c) > kDegenerate)) return true;
  const glm::vec3 n = glm::cross(b - a, c - a);
  return !(glm::dot(n, target.closest((a + b + c) / 3.0f).normal) > 0.0f);
}

class VertexMover {
 public:
  VertexMover(const SphericalAtlas& atlas, const MeshTopology& topology, std::span<const glm::uvec3> triangles,
              const TargetSurface& target, LiftedMesh& mesh)
      : atlas_(atlas), topology_(topology), triangles_(triangles), target_(target), mesh_(mesh) {}

  /// The template as it was at the start of the round, for finding faces near a moved one;
  /// `moved` bounds how far any vertex has moved since (so no near face is missed).
  void useScene(const TriangleScene* scene, float moved) {
    scene_ = scene;
    movedSince_ = moved;
  }
  float movedSince() const { return movedSince_; }

  // Tries positions between v and each neighbour, and the neighbours' mean; keeps the best one
  // that lowers the badness of v's faces and keeps them positive on the sphere.
  bool improve(std::uint32_t v) {
    const double current = badnessAround(v, glm::vec3(mesh_.surface[v]));
    if (current <= 0.0) return false;
    const dvec3 from = mesh_.sphere[v];
    dvec3 mean(0.0);
    std::vector<dvec3> candidates;
    const auto ring = topology_.ring(v);
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const dvec3 u = mesh_.sphere[ring[i]], w = mesh_.sphere[ring[(i + 1) % ring.size()]];
      mean += u;
      // Toward each neighbour and toward the middle of each edge of the ring: the star's corners
      // and sides, at several depths (the positivity test refuses what leaves the star).
      for (double t : {0.1, 0.25, 0.45, 0.65, 0.85}) {
        candidates.push_back(glm::normalize((1.0 - t) * from + t * u));
        candidates.push_back(glm::normalize((1.0 - t) * from + t * 0.5 * (u + w)));
      }
    }
    const dvec3 centre = glm::normalize(mean);
    for (double t : {0.25, 0.5, 0.75, 1.0}) candidates.push_back(glm::normalize((1.0 - t) * from + t * centre));

    double best = current;
    dvec3 bestSphere = from;
    AtlasPoint bestAt = mesh_.at[v];
    for (const dvec3& y : candidates) {
      if (!positiveAround(v, y)) continue;
      const AtlasPoint at = atlas_.locate(y, mesh_.at[v].face);
      const double badness = badnessAround(v, glm::vec3(atlas_.lift(at)), best);
      if (badness < best - 1e-9) best = badness, bestSphere = y, bestAt = at;
    }
    if (best >= current) return false;
    movedSince_ = std::max(movedSince_, float(glm::length(atlas_.lift(bestAt) - mesh_.surface[v])));
    mesh_.sphere[v] = bestSphere;
    mesh_.at[v] = bestAt;
    mesh_.surface[v] = atlas_.lift(bestAt);
    mesh_.normal[v] = atlas_.liftNormal(bestAt);
    return true;
  }

 private:
  glm::vec3 at(std::uint32_t u, std::uint32_t v, const glm::vec3& moved) const {
    return u == v ? moved : glm::vec3(mesh_.surface[u]);
  }

  // Flipped-face badness of v's faces, plus one for each face they intersect (sharing no vertex).
  // Stops counting once the sum reaches `bound` (a candidate that cannot win).
  double badnessAround(std::uint32_t v, const glm::vec3& moved,
                       double bound = std::numeric_limits<double>::infinity()) const {
    double sum = 0.0;
    const auto faces = topology_.faces(v);
    for (std::uint32_t f : faces) {
      const glm::uvec3 t = triangles_[f];
      sum += faceBadness(at(t.x, v, moved), at(t.y, v, moved), at(t.z, v, moved), target_);
    }
    if (!scene_) return sum;
    for (std::uint32_t f : faces) {
      if (sum >= bound) return sum;
      const glm::uvec3 t = triangles_[f];
      sum += double(intersections(t, at(t.x, v, moved), at(t.y, v, moved), at(t.z, v, moved)));
    }
    return sum;
  }

  std::size_t intersections(const glm::uvec3& t, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) const {
    const glm::vec3 centre = (a + b + c) / 3.0f;
    const float radius = std::max({glm::length(a - centre), glm::length(b - centre), glm::length(c - centre)});
    std::size_t count = 0;
    seen_.clear();
    scene_->forEachFaceNear(centre, radius * (1.0f + 1e-4f) + movedSince_ + 1e-30f, [&](std::uint32_t g) { seen_.push_back(g); });
    std::sort(seen_.begin(), seen_.end());
    seen_.erase(std::unique(seen_.begin(), seen_.end()), seen_.end());
    for (std::uint32_t g : seen_) {
      const glm::uvec3 s = triangles_[g];
      bool shares = false;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) shares = shares || t[i] == s[j];
      if (shares) continue;
      count += trianglesIntersect(dvec3(a), dvec3(b), dvec3(c), mesh_.surface[s.x], mesh_.surface[s.y], mesh_.surface[s.z]);
    }
    return count;
  }

  bool positiveAround(std::uint32_t v, const dvec3& y) const {
    for (std::uint32_t f : topology_.faces(v)) {
      const glm::uvec3 t = triangles_[f];
      auto s = [&](std::uint32_t u) { return u == v ? y : mesh_.sphere[u]; };
      if (!clearlyPositiveOnSphere(s(t.x), s(t.y), s(t.z))) return false;
    }
    return true;
  }

  const SphericalAtlas& atlas_;
  const MeshTopology& topology_;
  std::span<const glm::uvec3> triangles_;
  const TargetSurface& target_;
  LiftedMesh& mesh_;
  const TriangleScene* scene_ = nullptr;
  float movedSince_ = 0.0f;
  mutable std::vector<std::uint32_t> seen_;
};

std::vector<std::uint32_t> flippedFaceList(std::span<const glm::uvec3> triangles, const LiftedMesh& mesh,
                                           const TargetSurface& target) {
  std::vector<std::uint8_t> flipped(triangles.size(), 0);
  tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t f) {
    const glm::uvec3 t = triangles[f];
    flipped[f] = isBad(glm::vec3(mesh.surface[t.x]), glm::vec3(mesh.surface[t.y]), glm::vec3(mesh.surface[t.z]), target);
  });
  std::vector<std::uint32_t> list;
  for (std::uint32_t f = 0; f < triangles.size(); ++f)
    if (flipped[f]) list.push_back(f);
  return list;
}

}  // namespace

FlipRepairResult repairFlips(const SphericalAtlas& atlas, const MeshTopology& topology, std::span<const glm::uvec3> triangles,
                             const TargetSurface& target, std::span<const std::uint8_t> fixed, LiftedMesh& mesh, int rounds) {
  const auto started = std::chrono::steady_clock::now();
  FlipRepairResult result;
  VertexMover mover(atlas, topology, triangles, target, mesh);
  std::vector<glm::vec3> positions(mesh.surface.size());
  auto current = [&] {
    for (std::size_t v = 0; v < positions.size(); ++v) positions[v] = glm::vec3(mesh.surface[v]);
    return std::span<const glm::vec3>(positions);
  };
  TriangleScene scene(current(), triangles);
  std::vector<std::uint32_t> flipped = flippedFaceList(triangles, mesh, target);
  std::vector<FacePair> crossing = findSelfIntersections(scene);
  result.flippedBefore = flipped.size();
  result.intersectingBefore = crossing.size();
  for (; result.rounds < rounds && !(flipped.empty() && crossing.empty()); ++result.rounds) {
    mover.useScene(&scene, 0.0f);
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
    std::size_t moved = 0;
    for (std::uint32_t v : vertices)
      if ((fixed.empty() || !fixed[v]) && mover.improve(v)) ++moved;
    result.moves += moved;
    scene.updatePositions(current());
    flipped = flippedFaceList(triangles, mesh, target);
    crossing = findSelfIntersections(scene);
    if (moved == 0) break;
  }
  result.flippedAfter = flipped.size();
  result.intersectingAfter = crossing.size();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace sdm
