#pragma once
// The picture `sdm fit --preview` writes: before | after | error, one view each, one framing for
// all three so that sizes compare, and the error's colour bar underneath.
#include <glm/vec3.hpp>

#include <span>

#include "render/error_colouring.h"
#include "render/image.h"
#include "render/renderer.h"

namespace sdm {

struct FitPreviewInput {
  std::span<const glm::vec3> before;  // the template as placed, before the fit
  std::span<const glm::vec3> after;   // the fit (same vertices)
  std::span<const glm::uvec3> triangles;
  DistanceFunction measure;            // distances to the target (at vertices and inside faces)
  float targetDiagonal = 1.0f;        // for the legend's "% of the diagonal"
  std::span<const glm::vec3> targetPositions;  // the target, drawn as a ghost (optional)
  std::span<const glm::uvec3> targetTriangles;
  UpAxis up = UpAxis::Z;
  int size = 512;  // pixels per panel
};

Image renderFitPreview(Renderer& renderer, const FitPreviewInput& input);

}  // namespace sdm
