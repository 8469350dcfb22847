#include "target/triangle_soup.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <tuple>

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

void canonicalOrder(TriangleSoup& soup) {
  std::vector<std::uint32_t> byPosition(soup.positions.size());
  std::iota(byPosition.begin(), byPosition.end(), 0u);
  const auto lexicographic = [&](std::uint32_t a, std::uint32_t b) {
    const glm::vec3 &p = soup.positions[a], &q = soup.positions[b];
    return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
  };
  std::stable_sort(byPosition.begin(), byPosition.end(), lexicographic);
  std::vector<std::uint32_t> newIndex(byPosition.size());
  std::vector<glm::vec3> positions(byPosition.size());
  for (std::uint32_t i = 0; i < byPosition.size(); ++i) newIndex[byPosition[i]] = i, positions[i] = soup.positions[byPosition[i]];
  soup.positions = std::move(positions);
  for (glm::uvec3& t : soup.triangles) {
    t = {newIndex[t.x], newIndex[t.y], newIndex[t.z]};
    while (t.x > t.y || t.x > t.z) t = {t.y, t.z, t.x};  // the same triangle, same winding
  }
  std::sort(soup.triangles.begin(), soup.triangles.end(),
            [](const glm::uvec3& a, const glm::uvec3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); });
}

}  // namespace sdm
