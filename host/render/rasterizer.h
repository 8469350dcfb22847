#pragma once
// A small software rasterizer for looking at meshes and fits: orthographic views, a z-buffer,
// Lambert shading, per-vertex colours, and red for every face seen from behind (a fold or a
// flipped face shows up at once). A target can be drawn as a faint ghost.
#include <glm/vec3.hpp>

#include <span>
#include <string>
#include <vector>

#include "render/image.h"

namespace sdm {

struct RenderMesh {
  std::span<const glm::vec3> positions;
  std::span<const glm::uvec3> triangles;
  std::span<const glm::vec3> vertexColours;  // optional: replaces the shaded grey
  std::span<const std::uint8_t> redFaces;    // optional: faces drawn red whichever side is seen
};

struct View {
  std::string name;
  glm::vec3 direction;  // from the camera toward the scene
  glm::vec3 up;
};

/// front, side, top, three-quarter, back, bottom: the first `count` of them.
std::vector<View> standardViews(int count);

/// The region every view frames: a ball around the scene.
struct Framing {
  glm::vec3 centre{0.0f};
  float radius = 1.0f;
};
Framing frameAll(std::span<const glm::vec3> positions);

/// One view of `mesh` (and the ghost, if it has triangles) in a size x size image.
Image renderView(const RenderMesh& mesh, const View& view, const Framing& framing, int size,
                 const RenderMesh* ghost = nullptr);

/// Several views side by side in one row.
Image renderViews(const RenderMesh& mesh, const std::vector<View>& views, const Framing& framing, int size,
                  const RenderMesh* ghost = nullptr);

}  // namespace sdm
