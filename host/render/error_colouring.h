#pragma once
// The error picture's colours: distance to the target, measured at the vertices and inside every
// face (subdivision.h), through viridis. The distances come from a function the caller passes, so
// that this library needs no target surface of its own.
#include <functional>
#include <span>
#include <vector>

#include "render/rasterizer.h"
#include "render/subdivision.h"

namespace sdm {

/// Distances to the target of each of the points.
using DistanceFunction = std::function<std::vector<float>(std::span<const glm::vec3>)>;

struct ErrorColouring {
  SubdividedMesh mesh;
  std::vector<glm::vec3> colours;  // one per mesh vertex
  float largest = 0.0f;            // the largest distance measured
  float scale = 1.0f;              // the distance at the top of the colour bar
  /// The coloured mesh, lightly shaded so that colours still read against the bar.
  RenderMesh renderMesh() const;
};

/// `scale` > 0 fixes the top of the colour bar; otherwise it is the largest distance.
ErrorColouring colourByError(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                             const DistanceFunction& measure, float scale = 0.0f);

}  // namespace sdm
