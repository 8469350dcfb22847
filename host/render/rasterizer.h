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
  RenderMesh() = default;
  RenderMesh(std::span<const glm::vec3> p, std::span<const glm::uvec3> t) : positions(p), triangles(t) {}

  std::span<const glm::vec3> positions;
  std::span<const glm::uvec3> triangles;
  std::span<const glm::vec3> vertexColours;  // optional: replaces the shaded grey
  std::span<const std::uint8_t> redFaces;    // optional: faces drawn red whichever side is seen
  bool backFacesRed = true;  // off where only redFaces should be red (the flips picture)
  // How much the light darkens a face: 0.65 reads shape best on grey; colour-coded pictures use
  // less, so that a colour still matches its colour bar.
  float shading = 0.65f;
};

struct View {
  std::string name;
  glm::vec3 direction;  // from the camera toward the scene
  glm::vec3 up;
};

/// Which way is up in the pictures. sdm's primitives stand along z; many mesh files (glTF,
/// scanned data sets) use y.
enum class UpAxis { X, Y, Z };

/// front, side, top, three-quarter, back, bottom: the first `count` (1 to 6) of them, with `up`
/// pointing up in the picture except in the top and bottom views.
std::vector<View> standardViews(int count, UpAxis up = UpAxis::Z);

/// The region every view frames: a ball around the scene, drawn 0.95 times as wide as the view.
struct Framing {
  glm::vec3 centre{0.0f};
  float radius = 1.0f;
};
Framing frameAll(std::span<const glm::vec3> positions);

/// One view of `mesh` (and the ghost, if it has triangles) in a size x size image. The ghost is
/// tinted over what it covers: strongly where it is in front of the mesh or over the background,
/// faintly where the mesh hides it, not at all where the two coincide (a good fit stays clean).
Image renderView(const RenderMesh& mesh, const View& view, const Framing& framing, int size,
                 const RenderMesh* ghost = nullptr);

/// Several views side by side in one row.
Image renderViews(const RenderMesh& mesh, const std::vector<View>& views, const Framing& framing, int size,
                  const RenderMesh* ghost = nullptr);

}  // namespace sdm
