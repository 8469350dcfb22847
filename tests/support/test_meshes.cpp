#include "support/test_meshes.h"

#include <set>
#include <utility>

#include <glm/geometric.hpp>

#include <cmath>

namespace sdm::test {

Mesh tetrahedron() {
  Mesh mesh;
  mesh.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  return mesh;
}

Mesh octahedron() {
  Mesh mesh;
  mesh.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  mesh.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return mesh;
}

Mesh torus(int rows, int columns) {
  Mesh mesh;
  const float major = 1.0f, minor = 0.35f;
  for (int i = 0; i < rows; ++i) {
    const float u = 2.0f * float(M_PI) * float(i) / float(rows);
    for (int j = 0; j < columns; ++j) {
      const float v = 2.0f * float(M_PI) * float(j) / float(columns);
      mesh.positions.emplace_back((major + minor * std::cos(v)) * std::cos(u), (major + minor * std::cos(v)) * std::sin(u),
                                  minor * std::sin(v));
    }
  }
  auto index = [&](int i, int j) { return static_cast<unsigned>(((i % rows) * columns) + (j % columns)); };
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j) {
      const unsigned a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      mesh.triangles.emplace_back(a, b, c);
      mesh.triangles.emplace_back(a, c, d);
    }
  return mesh;
}

double signedVolume(const Mesh& mesh) {
  double volume = 0.0;
  for (const glm::uvec3& t : mesh.triangles)
    volume += glm::dot(glm::dvec3(mesh.positions[t.x]),
                       glm::cross(glm::dvec3(mesh.positions[t.y]), glm::dvec3(mesh.positions[t.z]))) / 6.0;
  return volume;
}

SeamedCube seamedCubeObj() {
  SeamedCube cube;
  cube.text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
  cube.text += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
  const int quads[6][4] = {{1, 4, 3, 2}, {5, 6, 7, 8}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 4, 8, 7}, {4, 1, 5, 8}};
  std::set<std::pair<int, int>> distinct;
  for (const auto& q : quads) {
    cube.text += "f";
    for (int k = 0; k < 4; ++k) {
      cube.text += ' ';
      cube.text += std::to_string(q[k]);
      cube.text += '/';
      cube.text += std::to_string(k + 1);
      distinct.insert({q[k], k});
    }
    cube.text += "\n";
  }
  cube.distinctCorners = distinct.size();
  return cube;
}

}  // namespace sdm::test
