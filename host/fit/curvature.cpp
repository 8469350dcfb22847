#include "fit/curvature.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sdm {

std::vector<float> absoluteMeanCurvature(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                         const MeshTopology& topology) {
  const std::size_t n = positions.size();
  std::vector<glm::dvec3> laplacian(n, glm::dvec3(0.0));
  std::vector<double> area(n, 0.0);
  for (const glm::uvec3& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      // The angle at corner k weights the opposite edge (i, j).
      const std::uint32_t o = t[k], i = t[(k + 1) % 3], j = t[(k + 2) % 3];
      const glm::dvec3 a = glm::dvec3(positions[i]) - glm::dvec3(positions[o]);
      const glm::dvec3 b = glm::dvec3(positions[j]) - glm::dvec3(positions[o]);
      const double crossLength = glm::length(glm::cross(a, b));
      if (!(crossLength > 0.0)) continue;
      const double cot = std::clamp(glm::dot(a, b) / crossLength, -1e3, 1e3);
      const glm::dvec3 edge = glm::dvec3(positions[j]) - glm::dvec3(positions[i]);
      laplacian[i] += 0.5 * cot * edge;
      laplacian[j] -= 0.5 * cot * edge;
    }
    const double faceArea = 0.5 * glm::length(glm::cross(glm::dvec3(positions[t.y]) - glm::dvec3(positions[t.x]),
                                                         glm::dvec3(positions[t.z]) - glm::dvec3(positions[t.x])));
    for (int k = 0; k < 3; ++k) area[t[k]] += faceArea / 3.0;
  }
  std::vector<float> curvature(n, 0.0f);
  for (std::size_t v = 0; v < n; ++v)
    if (area[v] > 0.0 && !topology.ring(std::uint32_t(v)).empty())
      curvature[v] = float(0.5 * glm::length(laplacian[v]) / area[v]);
  return curvature;
}

}  // namespace sdm
