#include "render/renderer.h"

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

// A GPU renderer plugs in here: try to create it, fall back to software when no device opens
// (docs/render.md).
std::unique_ptr<Renderer> makeRenderer() { return makeSoftwareRenderer(); }

}  // namespace sdm
