#pragma once
// The camera every renderer draws with: orthographic, looking along the view's direction, the
// framing ball 0.95 of the view wide, pixel (0, 0) the top-left corner, pixel centres at +0.5,
// and the light coming from the camera, a little from above and the right. One definition, so
// that the software and the Vulkan renderer cannot drift apart.
#include <glm/vec3.hpp>

#include "render/rasterizer.h"

namespace sdm {

struct Camera {
  glm::vec3 right, up, forward, centre;
  glm::vec3 light;  // unit vector toward the light
  float pixelsPerUnit, half;
  /// Pixel x, pixel y, and depth along forward from the framing centre.
  glm::vec3 project(const glm::vec3& p) const;
};

Camera cameraFor(const View& view, const Framing& framing, int size);

}  // namespace sdm
