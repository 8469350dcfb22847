#pragma once
// Inputs for the kernel-against-CPU-twin tests: random point sets and queries drawn with the
// project's deterministic generator, and meshes with their topology.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include "core/random.h"
#include "fit/fit_backend.h"
#include "geometry/mesh_topology.h"
#include "mesh/weld.h"
#include "primitives/primitives.h"

namespace sdm::test {

inline glm::vec3 randomInBox(Random& random, float half = 1.0f) {
  return {float((2.0 * random.uniform() - 1.0) * half), float((2.0 * random.uniform() - 1.0) * half),
          float((2.0 * random.uniform() - 1.0) * half)};
}

inline glm::vec3 randomDirection(Random& random) {
  for (;;) {
    const glm::vec3 v = randomInBox(random);
    const float length = glm::length(v);
    if (length > 0.1f && length <= 1.0f) return v / length;
  }
}

inline std::vector<WinnerQuery> randomQueries(Random& random, std::size_t count, float half = 1.2f) {
  std::vector<WinnerQuery> queries(count);
  for (WinnerQuery& q : queries) q = {randomInBox(random, half), randomDirection(random)};
  return queries;
}

/// A welded mesh and its topology, kept together (the topology refers to the triangles).
struct TestMesh {
  WeldedMesh mesh;
  std::unique_ptr<MeshTopology> topology;
};

inline TestMesh weldedWithTopology(const Mesh& input) {
  TestMesh out;
  out.mesh = weld(input);
  out.topology = std::make_unique<MeshTopology>(out.mesh.positions.size(), out.mesh.triangles);
  return out;
}

/// The icosphere of the given subdivision level: 10 * 4^level + 2 vertices.
inline TestMesh sphereMesh(int level) { return weldedWithTopology(makePrimitive(parsePrimitiveSpec("sphere:L" + std::to_string(level)))); }

/// Relative difference, with a floor so that values near zero compare absolutely.
inline double relativeDifference(double a, double b, double floor = 1e-30) {
  return std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), floor});
}

}  // namespace sdm::test

#include "fit/energy_minimization.h"

namespace sdm::test {

/// Control points scattered around the unit sphere (radius 0.9 to 1.1), and their eq. 3
/// correspondences with the faces of `m`.
inline std::vector<glm::vec3> pointsAroundSphere(Random& random, std::size_t count) {
  std::vector<glm::vec3> points(count);
  for (glm::vec3& p : points) p = float(0.9 + 0.2 * random.uniform()) * randomDirection(random);
  return points;
}

/// Candidates as energySweep makes them: each listed vertex stays put or moves a fraction w
/// towards each point of its faces.
inline EnergyCandidates candidatesFor(const TestMesh& m, std::span<const glm::vec3> positions,
                                      const FaceCorrespondences& c, std::span<const std::uint32_t> vertices, float w) {
  EnergyCandidates candidates;
  candidates.start.push_back(0);
  for (std::uint32_t v : vertices) {
    candidates.vertices.push_back(v);
    candidates.positions.push_back(positions[v]);
    for (std::uint32_t f : m.topology->faces(v))
      for (std::uint32_t p = c.start[f]; p < c.start[f + 1]; ++p)
        candidates.positions.push_back(positions[v] + w * (c.points[p] - positions[v]));
    candidates.start.push_back(std::uint32_t(candidates.positions.size()));
  }
  return candidates;
}

}  // namespace sdm::test
