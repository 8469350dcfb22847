#pragma once
// The polygons of a file as written, before triangulation. Kept in source documents so that a
// writer can give back quads and n-gons, in their order and with their corner order, as long as
// the mesh's triangles are still their fan triangulation.
#include <cstdint>
#include <glm/vec3.hpp>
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

/// Appends the fan (c0, ci, ci+1) of every polygon: the triangulation every reader uses.
void appendFanTriangles(std::span<const std::uint32_t> polygon, std::vector<glm::uvec3>& triangles);
void appendFanTriangles(const PolygonList& polygons, std::vector<glm::uvec3>& triangles);

/// True when `triangles` is exactly the fan triangulation of `polygons` (same order), i.e. the
/// mesh still has the file's faces and a writer may give the polygons back.
bool isFanTriangulationOf(std::span<const glm::uvec3> triangles, const PolygonList& polygons);

}  // namespace sdm
