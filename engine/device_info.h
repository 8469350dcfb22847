#pragma once
// What `sdm devices` lists and what device selection ranks: each physical device's type, driver,
// memory and compute limits, and the queue family the engine would compute on.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sdm::engine {

class Instance;

struct MemoryHeapInfo {
  VkDeviceSize bytes = 0;
  bool deviceLocal = false;
};

struct DeviceInfo {
  std::uint32_t index = 0;  // position in vkEnumeratePhysicalDevices, what `--device N` names
  VkPhysicalDevice handle = VK_NULL_HANDLE;
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  std::string driverName, driverInfo;  // e.g. "llvmpipe", "Mesa 22.3.6 (LLVM 15.0.6)"
  std::uint32_t apiVersion = 0, driverVersion = 0, vendorId = 0, deviceId = 0;

  std::vector<MemoryHeapInfo> heaps;
  VkDeviceSize deviceLocalBytes = 0;
  /// The host can map device-local memory (a CPU device, an integrated GPU, resizable BAR): buffers
  /// are then written and read in place, without staging copies.
  bool hostVisibleDeviceLocal = false;

  // Compute limits.
  std::uint32_t maxWorkGroupInvocations = 0;
  std::uint32_t maxWorkGroupSize[3] = {0, 0, 0};
  std::uint32_t maxWorkGroupCount[3] = {0, 0, 0};
  std::uint32_t maxSharedMemoryBytes = 0;
  std::uint32_t maxPushConstantsBytes = 0;
  std::uint32_t maxStorageBufferRange = 0;
  std::uint32_t subgroupSize = 0;
  float timestampPeriod = 0.0f;  // nanoseconds per timestamp tick
  bool floatAtomics = false;     // VK_EXT_shader_atomic_float (the kernels do not rely on it)

  /// The queue family the engine would use (see chooseComputeQueueFamily); none without compute.
  std::optional<std::uint32_t> computeQueueFamily;
  bool computeQueueDedicated = false;  // a compute family without graphics
  std::uint32_t timestampValidBits = 0;  // of that family; 0: no timestamps

  bool usable() const { return computeQueueFamily.has_value(); }
};

/// "discrete GPU", "integrated GPU", "virtual GPU", "CPU" or "other".
std::string deviceTypeName(VkPhysicalDeviceType type);
/// "1.3.230".
std::string apiVersionText(std::uint32_t version);

/// The compute queue family: prefer one without graphics (a dedicated compute queue does not
/// share its time with rendering), then one with timestamps, then the lowest index.
std::optional<std::uint32_t> chooseComputeQueueFamily(const std::vector<VkQueueFamilyProperties>& families);

DeviceInfo describeDevice(VkPhysicalDevice device, std::uint32_t index);
std::vector<DeviceInfo> describeDevices(const Instance& instance);

}  // namespace sdm::engine
