#pragma once
// Who draws the pictures. The software rasterizer (rasterizer.h) is always there; a GPU renderer
// (the Vulkan engine, later) implements the same interface and makeRenderer() prefers it when it
// can start. Callers build a RenderScene once and ask for all its views in one call, so that a GPU
// implementation uploads the mesh once.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "render/image.h"
#include "render/rasterizer.h"

namespace sdm {

/// What to draw: spans into the caller's arrays, valid for the duration of render().
struct RenderScene {
  RenderMesh mesh;
  const RenderMesh* ghost = nullptr;  // a target drawn faintly, or null
  Framing framing;
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  /// "software", "vulkan", ...: for logs and reports.
  virtual std::string name() const = 0;
  /// Each of `views` as a size x size image, in order. Every implementation draws the same
  /// picture: the conventions of rasterizer.h (orthographic framing, red back faces, ghost tint).
  virtual std::vector<Image> render(const RenderScene& scene, std::span<const View> views, int size) = 0;
};

/// The CPU rasterizer: no device, same result everywhere.
std::unique_ptr<Renderer> makeSoftwareRenderer();

/// The best renderer available here (today always the software one).
std::unique_ptr<Renderer> makeRenderer();

}  // namespace sdm
