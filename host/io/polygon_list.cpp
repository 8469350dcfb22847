#include "io/polygon_list.h"

#include <algorithm>

#include "core/tuning.h"
#include "io/ear_clipping.h"

namespace sdm {
namespace {

// Calls emit(a, m, b) for the triangles that fill the chain of corners a..b closed by the chord
// b-a, in corner order: first the part a..m, then (a, m, b), then m..b. The depth is log2 of the
// chain's length, so the recursion stays shallow for any polygon.
template <typename Emit>
void splitChain(std::size_t a, std::size_t b, Emit& emit) {
  if (b - a < 2) return;
  const std::size_t m = a + (b - a + 1) / 2;
  splitChain(a, m, emit);
  emit(a, m, b);
  splitChain(m, b, emit);
}

}  // namespace

void PolygonList::add(std::span<const std::uint32_t> corners) {
  indices.insert(indices.end(), corners.begin(), corners.end());
  offsets.push_back(indices.size());
}

void appendPolygonTriangles(std::span<const std::uint32_t> polygon, std::span<const glm::vec3> positions,
                            std::vector<glm::uvec3>& triangles) {
  if (polygon.size() < 3) return;
  if (polygon.size() > 3 && polygon.size() <= tuning::kMaxEarClippedCorners) {
    // Every quad of a large quad mesh passes here: the scratch is kept, not allocated each time.
    thread_local std::vector<glm::dvec2> projected;
    thread_local std::vector<glm::uvec3> local;
    local.clear();
    if (projectOntoPolygonPlane(polygon, positions, projected) && !isConvexPolygon(projected) && clipEars(projected, local)) {
      for (const glm::uvec3& t : local) triangles.emplace_back(polygon[t.x], polygon[t.y], polygon[t.z]);
      return;
    }
  }
  auto emit = [&](std::size_t a, std::size_t m, std::size_t b) {
    triangles.emplace_back(polygon[a], polygon[m], polygon[b]);
  };
  splitChain(0, polygon.size() - 1, emit);
}

void appendPolygonTriangles(const PolygonList& polygons, std::span<const glm::vec3> positions,
                            std::vector<glm::uvec3>& triangles) {
  for (std::size_t p = 0; p < polygons.size(); ++p) appendPolygonTriangles(polygons.polygon(p), positions, triangles);
}

std::optional<std::uint32_t> revisitedVertex(std::span<const std::uint32_t> polygon,
                                             std::vector<std::uint32_t>& scratch) {
  if (polygon.size() < 4) return std::nullopt;
  scratch.clear();
  for (std::size_t i = 0; i < polygon.size(); ++i)
    if (i == 0 || polygon[i] != polygon[i - 1]) scratch.push_back(polygon[i]);
  while (scratch.size() > 1 && scratch.back() == scratch.front()) scratch.pop_back();  // the closing edge
  std::sort(scratch.begin(), scratch.end());
  const auto repeat = std::adjacent_find(scratch.begin(), scratch.end());
  if (repeat == scratch.end()) return std::nullopt;
  return *repeat;
}

bool isTriangulationOf(std::span<const glm::uvec3> triangles, const PolygonList& polygons,
                       std::span<const glm::vec3> positions) {
  std::vector<glm::uvec3> expected;
  expected.reserve(triangles.size());
  appendPolygonTriangles(polygons, positions, expected);
  return std::equal(triangles.begin(), triangles.end(), expected.begin(), expected.end());
}

}  // namespace sdm
