#include "param/star_shape.h"

#include <glm/geometric.hpp>

namespace sdm {

bool isStarShaped(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles, const glm::vec3& centre) {
  for (const glm::uvec3& t : triangles) {
    const glm::dvec3 a(positions[t.x] - centre), b(positions[t.y] - centre), c(positions[t.z] - centre);
    if (!(glm::dot(a, glm::cross(b, c)) > 0.0)) return false;
  }
  return true;
}

}  // namespace sdm
