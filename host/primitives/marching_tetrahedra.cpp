#include "primitives/marching_tetrahedra.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <unordered_map>

namespace sdm {
namespace {

// Cube corners are numbered by bits: bit 0 = +x, bit 1 = +y, bit 2 = +z.
glm::ivec3 cornerOffset(int corner) {
  return {corner & 1, (corner >> 1) & 1, (corner >> 2) & 1};
}

using Tetrahedron = std::array<int, 4>;  // cube corners, each a bit subset of the next

// The six tetrahedra of the Kuhn split: one per order in which the axes are walked from corner 0
// to corner 7.
std::array<Tetrahedron, 6> kuhnTetrahedra() {
  std::array<Tetrahedron, 6> tets{};
  std::array<int, 3> axes = {0, 1, 2};
  int n = 0;
  do {
    const int c1 = 1 << axes[0];
    const int c2 = c1 | (1 << axes[1]);
    tets[n++] = {0, c1, c2, 7};
  } while (std::next_permutation(axes.begin(), axes.end()));
  return tets;
}

// A surface polygon inside one tetrahedron: 3 or 4 tetrahedron edges, each given by its two local
// vertex indices, in counter-clockwise order seen from the positive side.
struct Polygon {
  int size = 0;
  std::array<std::array<int, 2>, 4> edges{};
};

// Polygons for every tetrahedron and every pattern of negative vertices (bit v set when vertex v
// is inside). The winding is decided once, exactly, on edge midpoints in integer coordinates: the
// piecewise-linear zero set has the same cyclic order whatever the crossing points, so the
// winding found there holds for every sample values.
struct CaseTable {
  std::array<std::array<Polygon, 16>, 6> polygons{};

  CaseTable() {
    const auto tets = kuhnTetrahedra();
    for (int t = 0; t < 6; ++t) {
      for (int mask = 1; mask < 15; ++mask) {
        std::vector<int> inside, outside;
        for (int v = 0; v < 4; ++v) (mask >> v & 1 ? inside : outside).push_back(v);
        Polygon polygon;
        if (inside.size() == 1 || outside.size() == 1) {
          const int apex = inside.size() == 1 ? inside[0] : outside[0];
          for (int v = 0; v < 4; ++v)
            if (v != apex) polygon.edges[polygon.size++] = {apex, v};
        } else {
          const int a = inside[0], b = inside[1], c = outside[0], d = outside[1];
          polygon.size = 4;
          polygon.edges = {{{a, c}, {a, d}, {b, d}, {b, c}}};
        }
        // Newell normal of the midpoint polygon (doubled coordinates) against inside -> outside.
        auto point = [&](int v) { return glm::dvec3(2 * cornerOffset(tets[t][v])); };
        glm::dvec3 normal(0.0), insideSum(0.0), outsideSum(0.0);
        for (int i = 0; i < polygon.size; ++i) {
          const auto& e0 = polygon.edges[i];
          const auto& e1 = polygon.edges[(i + 1) % polygon.size];
          const glm::dvec3 p0 = 0.5 * (point(e0[0]) + point(e0[1]));
          const glm::dvec3 p1 = 0.5 * (point(e1[0]) + point(e1[1]));
          normal += glm::cross(p0, p1);
        }
        for (int v : inside) insideSum += point(v);
        for (int v : outside) outsideSum += point(v);
        const glm::dvec3 direction =
            outsideSum / static_cast<double>(outside.size()) - insideSum / static_cast<double>(inside.size());
        if (glm::dot(normal, direction) < 0.0)
          std::reverse(polygon.edges.begin(), polygon.edges.begin() + polygon.size);
        polygons[t][mask] = polygon;
      }
    }
  }
};

}  // namespace

PolygonMesh marchingTetrahedra(const ScalarGrid& grid) {
  static const std::array<Tetrahedron, 6> tets = kuhnTetrahedra();
  static const CaseTable table;
  // Nudging near-zero samples outwards bounds every crossing to the interior of its edge.
  const double nudge = 0.05 * grid.spacing;
  auto sample = [&](int i, int j, int k) {
    const double v = grid.at(i, j, k);
    return std::abs(v) < nudge ? nudge : v;
  };

  PolygonMesh mesh;
  std::unordered_map<std::uint64_t, std::uint32_t> crossings;  // (lower grid point, direction) -> vertex
  auto pointIndex = [&](glm::ivec3 g) {
    return (static_cast<std::uint64_t>(g.z) * grid.samples.y + static_cast<std::uint64_t>(g.y)) *
               grid.samples.x +
           static_cast<std::uint64_t>(g.x);
  };

  std::array<double, 8> values{};
  for (int k = 0; k + 1 < grid.samples.z; ++k) {
    for (int j = 0; j + 1 < grid.samples.y; ++j) {
      for (int i = 0; i + 1 < grid.samples.x; ++i) {
        int negatives = 0;
        for (int c = 0; c < 8; ++c) {
          const glm::ivec3 o = cornerOffset(c);
          values[c] = sample(i + o.x, j + o.y, k + o.z);
          negatives += values[c] < 0.0;
        }
        if (negatives == 0 || negatives == 8) continue;

        const glm::ivec3 base(i, j, k);
        // The vertex where the zero set crosses the edge between cube corners lo and hi (lo a bit
        // subset of hi); shared with every other tetrahedron and cube that has this edge.
        auto crossing = [&](int lo, int hi) {
          if (lo > hi) std::swap(lo, hi);
          const glm::ivec3 from = base + cornerOffset(lo);
          const std::uint64_t key = pointIndex(from) * 8 + static_cast<std::uint64_t>(hi ^ lo);
          const auto [it, inserted] =
              crossings.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
          if (inserted) {
            const double t = values[lo] / (values[lo] - values[hi]);
            const glm::dvec3 a = grid.origin + grid.spacing * glm::dvec3(from);
            const glm::dvec3 b = grid.origin + grid.spacing * glm::dvec3(base + cornerOffset(hi));
            mesh.positions.push_back(a + t * (b - a));
          }
          return it->second;
        };

        for (int t = 0; t < 6; ++t) {
          const Tetrahedron& tet = tets[t];
          int mask = 0;
          for (int v = 0; v < 4; ++v) mask |= (values[tet[v]] < 0.0) << v;
          if (mask == 0 || mask == 15) continue;
          const Polygon& polygon = table.polygons[t][mask];
          std::array<std::uint32_t, 4> corner{};
          for (int e = 0; e < polygon.size; ++e)
            corner[e] = crossing(tet[polygon.edges[e][0]], tet[polygon.edges[e][1]]);
          if (polygon.size == 3) {
            mesh.triangles.push_back({corner[0], corner[1], corner[2]});
          } else {
            // Split the quad along its shorter diagonal; either keeps the surface manifold.
            const auto& p = mesh.positions;
            if (glm::distance(p[corner[0]], p[corner[2]]) <= glm::distance(p[corner[1]], p[corner[3]])) {
              mesh.triangles.push_back({corner[0], corner[1], corner[2]});
              mesh.triangles.push_back({corner[0], corner[2], corner[3]});
            } else {
              mesh.triangles.push_back({corner[1], corner[2], corner[3]});
              mesh.triangles.push_back({corner[1], corner[3], corner[0]});
            }
          }
        }
      }
    }
  }
  return mesh;
}

}  // namespace sdm
