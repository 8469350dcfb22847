#pragma once
// The device the engine computes on (Kompute's "Manager"): the instance, the chosen physical
// device, a logical device with one queue (compute, or graphics and compute for the renderer),
// and the rules every submission follows: a fence waited with a timeout, and a device that was
// lost (or stopped answering) refuses all further work with the same clear error instead of
// hanging.
#include <vulkan/vulkan.h>

#include <chrono>
#include <memory>
#include <string>

#include "device_info.h"
#include "instance.h"

namespace sdm::engine {

/// Where buffers live. Auto: in host-visible memory on a CPU device or an integrated GPU (one
/// memory, so uploads and downloads are plain copies), else in device-local memory reached
/// through staging buffers.
enum class MemoryStrategy { Auto, HostVisible, Staging };

struct DeviceOptions {
  std::string device;                      // "" (the best), an index, or part of a device name
  bool validation = false;                 // Khronos validation layer, messages recorded
  bool synchronizationValidation = false;  // with validation: also check the barriers
  MemoryStrategy memory = MemoryStrategy::Auto;
  std::chrono::milliseconds fenceTimeout{std::chrono::seconds(60)};
  /// The queue must also draw (a family with graphics and compute), for the renderer. Off, the
  /// compute backend keeps its preferred family, a dedicated compute one where there is one.
  bool graphicsQueue = false;
};

class ComputeDevice {
 public:
  /// Throws VulkanError (no driver, no layer), DeviceSelectionError (no such device).
  explicit ComputeDevice(const DeviceOptions& options = {});
  ~ComputeDevice();
  ComputeDevice(const ComputeDevice&) = delete;
  ComputeDevice& operator=(const ComputeDevice&) = delete;

  const DeviceInfo& info() const { return info_; }
  VkDevice handle() const { return device_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queueFamily() const { return queueFamily_; }
  VkCommandPool commandPool() const { return commandPool_; }
  /// Buffers are host-visible and mapped (MemoryStrategy::HostVisible in effect).
  bool hostVisibleBuffers() const { return hostVisible_; }
  bool timestampsSupported() const { return info_.timestampValidBits > 0 && info_.timestampPeriod > 0.0f; }
  Instance& instance() { return *instance_; }
  ValidationMessages& validationMessages() { return instance_->validationMessages(); }
  const ValidationMessages& validationMessages() const { return instance_->validationMessages(); }

  /// A memory type among typeBits with all `required` flags, preferring one with `preferred`.
  std::uint32_t memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) const;

  /// Submits one command buffer and waits for `fence` (unsignalled) at most the fence timeout.
  /// Throws DeviceLostError on VK_ERROR_DEVICE_LOST or a timeout, and from then on for every call.
  void submitAndWait(VkCommandBuffer commands, VkFence fence);
  /// Throws DeviceLostError if the device was lost earlier.
  void requireUsable() const;
  bool lost() const { return !lostMessage_.empty(); }
  /// The device stopped answering and its last submission has still not finished: objects that
  /// work may use must be leaked rather than destroyed (destroying them could crash the driver).
  bool abandoned() const;

 private:
  std::unique_ptr<Instance> instance_;
  DeviceInfo info_;
  VkPhysicalDeviceMemoryProperties memory_{};
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queueFamily_ = 0;
  VkCommandPool commandPool_ = VK_NULL_HANDLE;
  bool hostVisible_ = false;
  std::chrono::milliseconds fenceTimeout_;
  std::string lostMessage_;
  VkFence unfinished_ = VK_NULL_HANDLE;  // the fence that timed out (owned by its sequence)
  mutable bool unfinishedEnded_ = false;
};

}  // namespace sdm::engine
