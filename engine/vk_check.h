#pragma once
// The one choke point for Vulkan results: every call that returns a VkResult goes through
// SDM_VK_CHECK, which throws VulkanError naming the call, the result and the source line, e.g.
//   vkAllocateMemory(device, &info, nullptr, &memory) failed with VK_ERROR_OUT_OF_DEVICE_MEMORY
//   (engine/device_buffer.cpp:61)
// A lost device throws DeviceLostError, which says what happened and that the device cannot be
// used again.
#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace sdm::engine {

/// "VK_ERROR_DEVICE_LOST" for VK_ERROR_DEVICE_LOST, "VkResult(-13)" for a code it does not know.
std::string resultName(VkResult result);

class VulkanError : public std::runtime_error {
 public:
  VulkanError(const std::string& message, VkResult result) : std::runtime_error(message), result_(result) {}
  VkResult result() const { return result_; }

 private:
  VkResult result_;
};

/// The device was lost (VK_ERROR_DEVICE_LOST) or stopped answering (a fence that did not signal
/// within the timeout). Everything on it is gone; every later use throws this again.
class DeviceLostError : public VulkanError {
 public:
  using VulkanError::VulkanError;
};

/// "file:line" with the path cut to the part below the repository's top folders.
std::string sourceLocation(const char* file, int line);

/// Throws unless result is VK_SUCCESS.
void checkVk(VkResult result, const char* call, const char* file, int line);

/// A zero-initialized Vulkan struct with its sType set: vkStruct<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO).
template <typename T>
T vkStruct(VkStructureType type) {
  T s{};
  s.sType = type;
  return s;
}

}  // namespace sdm::engine

#define SDM_VK_CHECK(call) ::sdm::engine::checkVk((call), #call, __FILE__, __LINE__)
