#include "geometry/self_intersection.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#include "geometry/triangle_intersection.h"

namespace sdm {
namespace {

bool shareVertex(const glm::uvec3& s, const glm::uvec3& t) {
  for (int i = 0; i < 3; ++i)
    if (s[i] == t.x || s[i] == t.y || s[i] == t.z) return true;
  return false;
}

struct Box {
  glm::vec3 lo, hi;
  bool overlaps(const Box& other) const {
    return glm::all(glm::lessThanEqual(lo, other.hi)) && glm::all(glm::lessThanEqual(other.lo, hi));
  }
};

}  // namespace

namespace {

// Pairs of faces[i] with the faces after it, or with any face when that one is not `listed`.
std::vector<FacePair> intersectionsOf(const TriangleScene& scene, std::span<const std::uint32_t> faces,
                                      const std::vector<std::uint8_t>* listed) {
  const auto positions = scene.positions();
  const auto triangles = scene.triangles();
  auto boxOf = [&](std::uint32_t f) {
    const glm::uvec3 t = triangles[f];
    return Box{glm::min(positions[t.x], glm::min(positions[t.y], positions[t.z])),
               glm::max(positions[t.x], glm::max(positions[t.y], positions[t.z]))};
  };
  tbb::enumerable_thread_specific<std::vector<FacePair>> found;
  tbb::enumerable_thread_specific<std::vector<std::uint32_t>> scratch;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, faces.size(), 64), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<FacePair>& pairs = found.local();
    std::vector<std::uint32_t>& candidates = scratch.local();
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      const std::uint32_t f = faces[i];
      const glm::uvec3 t = triangles[f];
      const glm::vec3 a = positions[t.x], b = positions[t.y], c = positions[t.z];
      const Box box = boxOf(f);
      // Any face that meets f meets f's bounding ball, so its box is among those the ball touches.
      // The slack keeps faces that touch f exactly from being lost to rounding of the ball.
      const glm::vec3 centre = (a + b + c) / 3.0f;
      const float radius = std::max({glm::length(a - centre), glm::length(b - centre), glm::length(c - centre)});
      candidates.clear();
      scene.forEachFaceNear(centre, radius * (1.0f + 1e-4f) + 1e-30f, [&](std::uint32_t g) {
        const bool once = listed == nullptr || (*listed)[g] ? g > f : g != f;  // each pair from one side
        if (once && box.overlaps(boxOf(g)) && !shareVertex(t, triangles[g])) candidates.push_back(g);
      });
      // A face may sit in more than one leaf of the hierarchy (spatial splits): test it once.
      std::sort(candidates.begin(), candidates.end());
      candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
      const glm::dvec3 da(a), db(b), dc(c), normal = triangleNormalOf(da, db, dc);
      for (std::uint32_t g : candidates) {
        const glm::uvec3 s = triangles[g];
        if (trianglesIntersect(da, db, dc, normal, glm::dvec3(positions[s.x]),
                               glm::dvec3(positions[s.y]), glm::dvec3(positions[s.z])))
          pairs.emplace_back(std::min(f, g), std::max(f, g));
      }
    }
  });
  std::vector<FacePair> all;
  for (const auto& pairs : found) all.insert(all.end(), pairs.begin(), pairs.end());
  std::sort(all.begin(), all.end());
  return all;
}

}  // namespace

std::vector<FacePair> findSelfIntersections(const TriangleScene& scene) {
  std::vector<std::uint32_t> all(scene.triangles().size());
  for (std::uint32_t f = 0; f < all.size(); ++f) all[f] = f;
  return intersectionsOf(scene, all, nullptr);
}

std::vector<FacePair> findSelfIntersections(const TriangleScene& scene, std::span<const std::uint32_t> faces) {
  std::vector<std::uint8_t> listed(scene.triangles().size(), 0);
  std::vector<std::uint32_t> unique;
  for (std::uint32_t f : faces)
    if (!listed[f]) listed[f] = 1, unique.push_back(f);
  return intersectionsOf(scene, unique, &listed);
}

}  // namespace sdm
