#include "render/camera.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace sdm {

glm::vec3 Camera::project(const glm::vec3& p) const {
  const glm::vec3 d = p - centre;
  return {half + glm::dot(d, right) * pixelsPerUnit, half - glm::dot(d, up) * pixelsPerUnit, glm::dot(d, forward)};
}

Camera cameraFor(const View& view, const Framing& framing, int size) {
  Camera c;
  c.forward = glm::normalize(view.direction);
  c.right = glm::normalize(glm::cross(c.forward, view.up));
  c.up = glm::cross(c.right, c.forward);
  c.centre = framing.centre;
  c.half = 0.5f * float(size);
  c.pixelsPerUnit = 0.95f * c.half / std::max(framing.radius, 1e-30f);
  c.light = glm::normalize(-c.forward + 0.5f * c.up + 0.3f * c.right);
  return c;
}

}  // namespace sdm
