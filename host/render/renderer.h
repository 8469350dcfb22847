#pragma once
// Who draws the pictures. The software rasterizer (rasterizer.h) is always there; the Vulkan
// renderer (vulkan_renderer.h) implements the same interface and makeRenderer() prefers it when a
// device opens. Callers build a RenderScene once and ask for all its views in one call, so that a
// GPU implementation uploads the mesh once.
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

enum class RendererChoice {
  Auto,      // Vulkan when a device opens, else software
  Vulkan,    // Vulkan or nothing
  Software,  // the CPU rasterizer
};

/// "auto", "vulkan" or "software"; throws InputError naming `option` otherwise.
RendererChoice parseRendererChoice(const std::string& text, const std::string& option = "--renderer");
/// SDM_RENDERER (auto, vulkan or software), Auto when it is unset or empty.
RendererChoice rendererChoiceFromEnvironment();

/// Auto: the Vulkan renderer when a device opens, else the software one, saying why on stderr in
/// one line (once per process). Vulkan: throws InputError with that reason when no device opens.
/// The device is the best one (engine/device_selection.h), with the validation layer when
/// SDM_VULKAN_VALIDATION is set.
std::unique_ptr<Renderer> makeRenderer(RendererChoice choice);
/// makeRenderer(rendererChoiceFromEnvironment()): what every caller without its own option uses.
std::unique_ptr<Renderer> makeRenderer();

}  // namespace sdm
