#include "io/polygon_list.h"

namespace sdm {

void PolygonList::add(std::span<const std::uint32_t> corners) {
  indices.insert(indices.end(), corners.begin(), corners.end());
  offsets.push_back(indices.size());
}

void appendFanTriangles(std::span<const std::uint32_t> polygon, std::vector<glm::uvec3>& triangles) {
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
    triangles.emplace_back(polygon[0], polygon[i], polygon[i + 1]);
}

void appendFanTriangles(const PolygonList& polygons, std::vector<glm::uvec3>& triangles) {
  for (std::size_t p = 0; p < polygons.size(); ++p) appendFanTriangles(polygons.polygon(p), triangles);
}

bool isFanTriangulationOf(std::span<const glm::uvec3> triangles, const PolygonList& polygons) {
  std::size_t t = 0;
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const auto polygon = polygons.polygon(p);
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i, ++t) {
      if (t >= triangles.size()) return false;
      if (triangles[t] != glm::uvec3(polygon[0], polygon[i], polygon[i + 1])) return false;
    }
  }
  return t == triangles.size();
}

}  // namespace sdm
