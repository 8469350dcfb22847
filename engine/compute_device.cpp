#include "compute_device.h"

#include <vector>

#include "device_selection.h"
#include "vk_check.h"

namespace sdm::engine {
namespace {

// The first family that draws and computes (Vulkan guarantees one on any device with graphics).
std::uint32_t graphicsQueueFamily(const DeviceInfo& info) {
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(info.handle, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(info.handle, &count, families.data());
  constexpr VkQueueFlags wanted = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (std::uint32_t i = 0; i < count; ++i)
    if ((families[i].queueFlags & wanted) == wanted && families[i].queueCount > 0) return i;
  throw VulkanError(info.name + " has no queue that can draw (compute only)", VK_ERROR_FEATURE_NOT_PRESENT);
}

}  // namespace

ComputeDevice::ComputeDevice(const DeviceOptions& options)
    : instance_(std::make_unique<Instance>(InstanceOptions{options.validation, options.synchronizationValidation})),
      fenceTimeout_(options.fenceTimeout) {
  const std::vector<DeviceInfo> devices = describeDevices(*instance_);
  info_ = devices[selectDevice(devices, options.device)];
  vkGetPhysicalDeviceMemoryProperties(info_.handle, &memory_);
  queueFamily_ = options.graphicsQueue ? graphicsQueueFamily(info_) : *info_.computeQueueFamily;

  const float priority = 1.0f;
  auto queueInfo = vkStruct<VkDeviceQueueCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO);
  queueInfo.queueFamilyIndex = queueFamily_;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  auto deviceInfo = vkStruct<VkDeviceCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO);
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  SDM_VK_CHECK(vkCreateDevice(info_.handle, &deviceInfo, nullptr, &device_));
  vkGetDeviceQueue(device_, queueInfo.queueFamilyIndex, 0, &queue_);

  auto poolInfo = vkStruct<VkCommandPoolCreateInfo>(VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO);
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = queueInfo.queueFamilyIndex;
  const VkResult result = vkCreateCommandPool(device_, &poolInfo, nullptr, &commandPool_);
  if (result != VK_SUCCESS) {
    vkDestroyDevice(device_, nullptr);
    SDM_VK_CHECK(result);
  }

  const bool unified = info_.type == VK_PHYSICAL_DEVICE_TYPE_CPU || info_.type == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU;
  hostVisible_ = options.memory == MemoryStrategy::HostVisible || (options.memory == MemoryStrategy::Auto && unified);
}

ComputeDevice::~ComputeDevice() {
  if (abandoned()) {
    // Leaked on purpose, the instance too (destroying it destroys the device): the driver may
    // still be running the last submission.
    (void)instance_.release();
    return;
  }
  if (!lost()) vkDeviceWaitIdle(device_);  // no check: a destructor does not throw
  vkDestroyCommandPool(device_, commandPool_, nullptr);
  vkDestroyDevice(device_, nullptr);
}

std::uint32_t ComputeDevice::memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                                        VkMemoryPropertyFlags preferred) const {
  std::optional<std::uint32_t> found;
  for (std::uint32_t t = 0; t < memory_.memoryTypeCount; ++t) {
    const VkMemoryPropertyFlags flags = memory_.memoryTypes[t].propertyFlags;
    if (!(typeBits & (1u << t)) || (flags & required) != required) continue;
    if ((flags & preferred) == preferred) return t;
    if (!found) found = t;
  }
  if (!found)
    throw VulkanError(info_.name + " has no memory type with the properties a buffer needs (flags " +
                          std::to_string(required) + ")",
                      VK_ERROR_FEATURE_NOT_PRESENT);
  return *found;
}

void ComputeDevice::requireUsable() const {
  if (lost()) throw DeviceLostError(lostMessage_, VK_ERROR_DEVICE_LOST);
}

bool ComputeDevice::abandoned() const {
  if (unfinished_ == VK_NULL_HANDLE || unfinishedEnded_) return false;
  // Once the late work has ended, the fence's owner may destroy it: remember, ask no more.
  unfinishedEnded_ = vkGetFenceStatus(device_, unfinished_) == VK_SUCCESS;
  return !unfinishedEnded_;
}

void ComputeDevice::submitAndWait(VkCommandBuffer commands, VkFence fence) {
  requireUsable();
  auto submit = vkStruct<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands;
  try {
    SDM_VK_CHECK(vkQueueSubmit(queue_, 1, &submit, fence));
  } catch (const DeviceLostError& e) {
    lostMessage_ = e.what();
    throw;
  }
  const auto timeout = std::uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(fenceTimeout_).count());
  const VkResult waited = vkWaitForFences(device_, 1, &fence, VK_TRUE, timeout);
  if (waited == VK_TIMEOUT) {
    lostMessage_ = "the Vulkan device " + info_.name + " did not finish a submission within " +
                   std::to_string(fenceTimeout_.count()) + " ms: it is hung or lost, and sdm does not use it again";
    // Keep the fence's work in view: nothing it uses may be destroyed before it ends.
    unfinished_ = fence;
    throw DeviceLostError(lostMessage_, VK_TIMEOUT);
  }
  try {
    SDM_VK_CHECK(waited);
  } catch (const DeviceLostError& e) {
    lostMessage_ = e.what();
    throw;
  }
}

}  // namespace sdm::engine
