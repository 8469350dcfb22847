#pragma once
// Images drawn into without a window: a depth image and, optionally, a colour image of one size,
// with the render pass and framebuffer that draw into them, and the copies that read them back
// into a buffer. The render pass clears both at its start and leaves them ready to be copied at
// its end, so one target is drawn, read back and drawn again within one command buffer (each
// view of a picture in turn) with no barrier of the caller's own.
#include <vulkan/vulkan.h>

#include <cstdint>

namespace sdm::engine {

class ComputeDevice;
class DeviceBuffer;

/// 32-bit float RGBA: the host rounds colours to bytes itself, exactly as a CPU renderer would.
inline constexpr VkFormat kOffscreenColourFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
inline constexpr VkFormat kOffscreenDepthFormat = VK_FORMAT_D32_SFLOAT;
inline constexpr VkDeviceSize kOffscreenColourTexelBytes = 16;
inline constexpr VkDeviceSize kOffscreenDepthTexelBytes = 4;

struct OffscreenTargetShape {
  std::uint32_t width = 0, height = 0;
  bool colour = true;  // false: depth only (a pass that only needs to know what is nearest)
};

class OffscreenTarget {
 public:
  /// Throws VulkanError when the device cannot draw into or copy from these formats.
  OffscreenTarget(ComputeDevice& device, const OffscreenTargetShape& shape);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  const OffscreenTargetShape& shape() const { return shape_; }
  /// For pipelines: they are made for the render pass they draw in.
  VkRenderPass renderPass() const { return renderPass_; }
  VkDeviceSize colourBytes() const { return shape_.colour ? texels() * kOffscreenColourTexelBytes : 0; }
  VkDeviceSize depthBytes() const { return texels() * kOffscreenDepthTexelBytes; }

  /// Starts the render pass: colour cleared to `clearColour`, depth to 1 (the farthest).
  void begin(VkCommandBuffer commands, const float (&clearColour)[4]) const;
  void end(VkCommandBuffer commands) const;
  /// After end(): copies the colour texels (a multiple of 16 bytes in) or the depth texels (of
  /// 4) into `buffer` at `offset`, rows top first, tightly packed. The caller then downloads the
  /// buffer (CommandSequence::download), which orders the host's read.
  void copyColourTo(VkCommandBuffer commands, const DeviceBuffer& buffer, VkDeviceSize offset) const;
  void copyDepthTo(VkCommandBuffer commands, const DeviceBuffer& buffer, VkDeviceSize offset) const;

 private:
  struct Attachment {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
  };
  VkDeviceSize texels() const { return VkDeviceSize(shape_.width) * shape_.height; }
  void copy(VkCommandBuffer commands, VkImage image, VkImageAspectFlags aspect, const DeviceBuffer& buffer, VkDeviceSize offset) const;
  Attachment makeAttachment(VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect);
  void release(Attachment& attachment);
  void makeRenderPass();

  ComputeDevice& device_;
  OffscreenTargetShape shape_;
  Attachment colour_, depth_;
  VkRenderPass renderPass_ = VK_NULL_HANDLE;
  VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
};

}  // namespace sdm::engine
