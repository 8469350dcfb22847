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

std::vector<TriangleSoup> splitPieces(const TriangleSoup& soup) {
  std::vector<std::uint32_t> parent(soup.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&parent](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const glm::uvec3& t : soup.triangles) parent[find(t.x)] = find(t.y), parent[find(t.y)] = find(t.z);
  std::vector<std::uint32_t> pieceOfRoot(soup.positions.size(), ~0u);
  std::vector<TriangleSoup> pieces;
  std::vector<std::uint32_t> index(soup.positions.size(), ~0u);
  for (const glm::uvec3& t : soup.triangles) {
    std::uint32_t& piece = pieceOfRoot[find(t.x)];
    if (piece == ~0u) piece = std::uint32_t(pieces.size()), pieces.emplace_back();
    TriangleSoup& out = pieces[piece];
    glm::uvec3 renumbered;
    for (int k = 0; k < 3; ++k) {
      if (index[t[k]] == ~0u) index[t[k]] = std::uint32_t(out.positions.size()), out.positions.push_back(soup.positions[t[k]]);
      renumbered[k] = index[t[k]];
    }
    out.triangles.push_back(renumbered);
  }
  std::vector<double> area(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) area[i] = soupArea(pieces[i]);
  std::vector<std::size_t> order(pieces.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return area[a] > area[b]; });
  std::vector<TriangleSoup> sorted;
  for (std::size_t i : order) sorted.push_back(std::move(pieces[i]));
  return sorted;
}

TriangleSoup largestPiece(const TriangleSoup& soup, double& areaShare) {
  std::vector<TriangleSoup> pieces = splitPieces(soup);
  if (pieces.empty()) {
    areaShare = 0.0;
    return {};
  }
  const double total = soupArea(soup);
  areaShare = total > 0.0 ? soupArea(pieces.front()) / total : 0.0;
  return std::move(pieces.front());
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
