#include "target/triangle_soup.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <numeric>

#include "geometry/triangle_geometry.h"

namespace sdm {

double soupArea(const TriangleSoup& soup) {
  double area = 0.0;
  for (const glm::uvec3& t : soup.triangles)
    area += triangleArea(soup.positions[t.x], soup.positions[t.y], soup.positions[t.z]);
  return area;
}

TriangleSoup largestPiece(const TriangleSoup& soup, double& areaShare) {
  std::vector<std::uint32_t> parent(soup.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&parent](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const glm::uvec3& t : soup.triangles) parent[find(t.x)] = find(t.y), parent[find(t.y)] = find(t.z);
  std::vector<double> area(soup.positions.size(), 0.0);
  double total = 0.0;
  for (const glm::uvec3& t : soup.triangles) {
    const double a = triangleArea(soup.positions[t.x], soup.positions[t.y], soup.positions[t.z]);
    area[find(t.x)] += a, total += a;
  }
  const std::uint32_t largest = std::uint32_t(std::max_element(area.begin(), area.end()) - area.begin());
  areaShare = total > 0.0 ? area[largest] / total : 0.0;
  TriangleSoup piece;
  std::vector<std::uint32_t> index(soup.positions.size(), ~0u);
  for (const glm::uvec3& t : soup.triangles) {
    if (find(t.x) != largest) continue;
    glm::uvec3 renumbered;
    for (int k = 0; k < 3; ++k) {
      if (index[t[k]] == ~0u) index[t[k]] = std::uint32_t(piece.positions.size()), piece.positions.push_back(soup.positions[t[k]]);
      renumbered[k] = index[t[k]];
    }
    piece.triangles.push_back(renumbered);
  }
  return piece;
}

bool orientOutward(TriangleSoup& closed) {
  // The signed volume of a closed surface is positive when its triangles face outward.
  double volume = 0.0;
  for (const glm::uvec3& t : closed.triangles) {
    const glm::dvec3 a(closed.positions[t.x]), b(closed.positions[t.y]), c(closed.positions[t.z]);
    volume += glm::dot(a, glm::cross(b, c));
  }
  if (volume >= 0.0) return false;
  for (glm::uvec3& t : closed.triangles) std::swap(t.y, t.z);
  return true;
}

}  // namespace sdm
