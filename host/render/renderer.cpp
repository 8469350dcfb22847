#include "render/renderer.h"

#include <atomic>
#include <cstdlib>
#include <iostream>

#include "core/errors.h"
#include "instance.h"
#include "render/vulkan_renderer.h"

namespace sdm {
namespace {

class SoftwareRenderer final : public Renderer {
 public:
  std::string name() const override { return "software"; }
  std::vector<Image> render(const RenderScene& scene, std::span<const View> views, int size) override {
    std::vector<Image> images;
    images.reserve(views.size());
    for (const View& view : views) images.push_back(renderView(scene.mesh, view, scene.framing, size, scene.ghost));
    return images;
  }
};

}  // namespace

std::unique_ptr<Renderer> makeSoftwareRenderer() { return std::make_unique<SoftwareRenderer>(); }

RendererChoice parseRendererChoice(const std::string& text, const std::string& option) {
  if (text == "auto") return RendererChoice::Auto;
  if (text == "vulkan") return RendererChoice::Vulkan;
  if (text == "software") return RendererChoice::Software;
  throw InputError(option + ": unknown renderer '" + text + "' (auto, vulkan or software)");
}

RendererChoice rendererChoiceFromEnvironment() {
  const char* value = std::getenv("SDM_RENDERER");
  return value && *value ? parseRendererChoice(value, "SDM_RENDERER") : RendererChoice::Auto;
}

// Vulkan first, software when no device opens (docs/render.md): every caller (sdm render, the fit
// preview) comes through here, so a renderer plugs in behind this one function.
std::unique_ptr<Renderer> makeRenderer(RendererChoice choice) {
  if (choice == RendererChoice::Software) return makeSoftwareRenderer();
  try {
    engine::DeviceOptions options;
    options.validation = engine::validationRequestedByEnvironment();
    return std::make_unique<VulkanRenderer>(options);
  } catch (const std::exception& e) {
    if (choice == RendererChoice::Vulkan) throw InputError(std::string("the Vulkan renderer cannot start: ") + e.what());
    // Once per process: a program drawing many pictures says it once.
    static std::atomic<bool> said{false};
    if (!said.exchange(true))
      std::cerr << "sdm: drawing with the software renderer: the Vulkan renderer cannot start (" << e.what() << ")\n";
    return makeSoftwareRenderer();
  }
}

std::unique_ptr<Renderer> makeRenderer() { return makeRenderer(rendererChoiceFromEnvironment()); }

}  // namespace sdm
