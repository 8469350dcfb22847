#include "geometry/surface_sampling.h"

#include <glm/geometric.hpp>

#include <cmath>

#include "core/random.h"

namespace sdm {

std::vector<glm::vec3> sampleSurface(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                     std::size_t count, std::uint64_t seed) {
  std::vector<double> areas(triangles.size());
  double total = 0.0;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const glm::dvec3 a(positions[triangles[f].x]), b(positions[triangles[f].y]), c(positions[triangles[f].z]);
    total += areas[f] = 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  std::vector<glm::vec3> samples;
  if (!(total > 0.0) || !std::isfinite(total)) return samples;
  Random random(seed);
  const WeightedSampler byArea(areas);
  samples.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const glm::uvec3 t = triangles[byArea.draw(random)];
    const double r1 = std::sqrt(random.uniform()), r2 = random.uniform();
    const glm::dvec3 a(positions[t.x]), b(positions[t.y]), c(positions[t.z]);
    samples.emplace_back((1.0 - r1) * a + r1 * (1.0 - r2) * b + r1 * r2 * c);
  }
  return samples;
}

}  // namespace sdm
