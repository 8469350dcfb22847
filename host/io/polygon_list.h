#pragma once
// The polygons of a file as written, before triangulation. Kept in source documents so that a
// writer can give back quads and n-gons, in their order and with their corner order, as long as
// the mesh's triangles are still their triangulation.
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <vector>

namespace sdm {

struct PolygonList {
  std::vector<std::size_t> offsets{0};  // polygon i is indices[offsets[i] .. offsets[i + 1])
  std::vector<std::uint32_t> indices;

  std::size_t size() const { return offsets.size() - 1; }
  std::span<const std::uint32_t> polygon(std::size_t i) const {
    return std::span(indices).subspan(offsets[i], offsets[i + 1] - offsets[i]);
  }
  void add(std::span<const std::uint32_t> corners);
};

/// Appends the triangulation every reader uses: n - 2 triangles, each in the polygon's cyclic
/// corner order. A convex polygon (in the plane of its Newell normal): triangles and quads get the
/// fan (c0 c1 c2), (c0 c2 c3); larger polygons are split in halves recursively (triangle (ca, cm,
/// cb) with cm halfway between ca and cb, then each side), so that a polygon of n corners becomes
/// triangles of depth log2 n instead of a fan of slivers that all span it: drawing a fan costs n
/// times the polygon's area, these cost about log2 n times. Linear in n. A polygon that is not
/// convex (an L-shaped face, a dart) is ear-clipped (io/ear_clipping.h), because the halving's
/// triangles would cover its notches and overlap; one that crosses itself keeps the halving.
/// `positions` are indexed by the polygon's corners.
void appendPolygonTriangles(std::span<const std::uint32_t> polygon, std::span<const glm::vec3> positions,
                            std::vector<glm::uvec3>& triangles);
void appendPolygonTriangles(const PolygonList& polygons, std::span<const glm::vec3> positions,
                            std::vector<glm::uvec3>& triangles);

/// The first vertex (in sorted order) that a polygon of 4 or more corners comes back to after
/// leaving it, or nothing. Such a polygon winds over itself: any triangulation of it overlaps
/// (30,000 corners over 3 vertices give 10,000 copies of one triangle as a fan, 21,000 halved),
/// so readers refuse it. A corner repeated next to itself ("4 a b c c", a triangle written as a
/// quad) is only a zero-length edge and is not counted; neither are triangles, whose repeats
/// validation reports as degenerate faces. `scratch` is working memory, so that readers allocate
/// once. O(n log n).
std::optional<std::uint32_t> revisitedVertex(std::span<const std::uint32_t> polygon,
                                             std::vector<std::uint32_t>& scratch);

/// True when `triangles` is exactly appendPolygonTriangles of `polygons` at `positions` (same
/// order): then the mesh still has the file's faces, and a file that gives the polygons back reads
/// as the same triangles. A fit that moves a polygon's corners so that it triangulates otherwise
/// (an L that became convex) makes writers fall back to triangles.
bool isTriangulationOf(std::span<const glm::uvec3> triangles, const PolygonList& polygons,
                       std::span<const glm::vec3> positions);

}  // namespace sdm
