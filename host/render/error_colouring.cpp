#include "render/error_colouring.h"

#include <algorithm>

#include "render/colour_map.h"

namespace sdm {

RenderMesh ErrorColouring::renderMesh() const {
  RenderMesh m{mesh.positions, mesh.triangles};
  m.vertexColours = colours;
  m.shading = 0.3f;
  return m;
}

ErrorColouring colourByError(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                             const DistanceFunction& measure, float scale) {
  ErrorColouring out;
  out.mesh = subdivideMidpoints(positions, triangles, samplingLevelsFor(triangles.size()));
  const std::vector<float> distances = measure(out.mesh.positions);
  out.largest = 0.0f;
  for (float d : distances) out.largest = std::max(out.largest, d);
  out.scale = scale > 0.0f ? scale : defaultErrorScale(distances);
  out.colours = errorColours(distances, out.scale);
  return out;
}

}  // namespace sdm
