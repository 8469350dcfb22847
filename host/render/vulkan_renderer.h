#pragma once
// The renderer that draws through the engine on a Vulkan device (a GPU, or lavapipe on the CPU):
// the same pictures as the software rasterizer (renderer.h's contract), the mesh uploaded once
// per render() and every view drawn in one submission. The mesh pass draws colour and depth; the
// ghost pass draws only the ghost's depth; the host then rounds the colours to bytes and tints
// the ghost (ghost_tint.h), exactly as the software renderer does.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "compute_device.h"
#include "render/renderer.h"

namespace sdm {

class VulkanRenderer final : public Renderer {
 public:
  /// Opens the device (`options.graphicsQueue` is forced on) and builds the pipelines. Throws
  /// engine::VulkanError or engine::DeviceSelectionError when there is no device that can draw.
  explicit VulkanRenderer(engine::DeviceOptions options = {});
  ~VulkanRenderer() override;

  /// "vulkan (llvmpipe (LLVM 15.0.6, 256 bits))".
  std::string name() const override;
  /// Throws std::invalid_argument for a mesh that indexes past its vertices or whose colour or
  /// red-face lists do not match it; engine errors for a device that fails.
  std::vector<Image> render(const RenderScene& scene, std::span<const View> views, int size) override;

  engine::ComputeDevice& device() { return *device_; }

 private:
  struct Gpu;  // targets, pipelines, bindings
  std::unique_ptr<engine::ComputeDevice> device_;
  std::unique_ptr<Gpu> gpu_;
};

}  // namespace sdm
