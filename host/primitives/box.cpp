// Axis-aligned box: each face a grid of near-square cells. Vertices come from one lattice over the
// whole box, so faces meeting at an edge share its vertices and the mesh is closed with no
// duplicates.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <unordered_map>

#include "primitives/primitive_shapes.h"

namespace sdm {
namespace {

// `resolution` cells along the longest edge; shorter edges get proportionally fewer (at least
// one) so that cells stay close to square.
glm::ivec3 cellsOf(const PrimitiveSpec& spec) {
  const float longest = std::max({spec.size.x, spec.size.y, spec.size.z});
  glm::ivec3 cells;
  for (int a = 0; a < 3; ++a)
    cells[a] = std::max(
        1, static_cast<int>(std::lround(static_cast<double>(spec.resolution) * spec.size[a] / longest)));
  return cells;
}

}  // namespace

double boxVertexCount(const PrimitiveSpec& spec) {
  const glm::dvec3 c(cellsOf(spec));
  return 2.0 * (c.x * c.y + c.y * c.z + c.z * c.x) + 2.0;  // the lattice's points on the surface
}

Mesh makeBox(const PrimitiveSpec& spec) {
  const glm::ivec3 cells = cellsOf(spec);

  const glm::dvec3 center(spec.center), size(spec.size);
  Mesh mesh;
  std::unordered_map<std::uint64_t, std::uint32_t> lattice;
  auto vertex = [&](glm::ivec3 ijk) {
    const std::uint64_t key =
        (static_cast<std::uint64_t>(ijk.x) * (cells.y + 1) + static_cast<std::uint64_t>(ijk.y)) *
            (cells.z + 1) +
        static_cast<std::uint64_t>(ijk.z);
    const auto [it, inserted] = lattice.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
    if (inserted) {
      glm::dvec3 p, normal(0.0);
      for (int a = 0; a < 3; ++a) {
        p[a] = center[a] + size[a] * (static_cast<double>(ijk[a]) / cells[a] - 0.5);
        if (ijk[a] == 0) normal[a] = -1.0;
        if (ijk[a] == cells[a]) normal[a] = 1.0;
      }
      mesh.positions.emplace_back(p);
      mesh.normals.emplace_back(glm::normalize(normal));
    }
    return it->second;
  };

  for (int axis = 0; axis < 3; ++axis) {
    for (const int positive : {0, 1}) {
      // (u, v) with u x v pointing out of this face, so cells wind counter-clockwise from outside.
      const int u = positive ? (axis + 1) % 3 : (axis + 2) % 3;
      const int v = positive ? (axis + 2) % 3 : (axis + 1) % 3;
      for (int i = 0; i < cells[u]; ++i) {
        for (int j = 0; j < cells[v]; ++j) {
          auto corner = [&](int di, int dj) {
            glm::ivec3 ijk;
            ijk[axis] = positive ? cells[axis] : 0;
            ijk[u] = i + di;
            ijk[v] = j + dj;
            return vertex(ijk);
          };
          const std::uint32_t c00 = corner(0, 0), c10 = corner(1, 0), c11 = corner(1, 1), c01 = corner(0, 1);
          mesh.triangles.push_back({c00, c10, c11});
          mesh.triangles.push_back({c00, c11, c01});
        }
      }
    }
  }
  return mesh;
}

}  // namespace sdm
