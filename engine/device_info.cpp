#include "device_info.h"

#include <algorithm>
#include <cstring>

#include "instance.h"
#include "vk_check.h"

namespace sdm::engine {

std::string deviceTypeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

std::string apiVersionText(std::uint32_t version) {
  return std::to_string(VK_API_VERSION_MAJOR(version)) + "." + std::to_string(VK_API_VERSION_MINOR(version)) + "." +
         std::to_string(VK_API_VERSION_PATCH(version));
}

std::optional<std::uint32_t> chooseComputeQueueFamily(const std::vector<VkQueueFamilyProperties>& families) {
  std::optional<std::uint32_t> best;
  auto score = [&](std::uint32_t i) {
    const VkQueueFamilyProperties& f = families[i];
    return (f.queueFlags & VK_QUEUE_GRAPHICS_BIT ? 0 : 2) + (f.timestampValidBits > 0 ? 1 : 0);
  };
  for (std::uint32_t i = 0; i < families.size(); ++i) {
    if (!(families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) || families[i].queueCount == 0) continue;
    if (!best || score(i) > score(*best)) best = i;
  }
  return best;
}

DeviceInfo describeDevice(VkPhysicalDevice device, std::uint32_t index) {
  DeviceInfo info;
  info.index = index;
  info.handle = device;

  VkPhysicalDeviceProperties basic{};
  vkGetPhysicalDeviceProperties(device, &basic);
  info.name = basic.deviceName;
  info.type = basic.deviceType;
  info.apiVersion = basic.apiVersion;
  info.driverVersion = basic.driverVersion;
  info.vendorId = basic.vendorID;
  info.deviceId = basic.deviceID;
  const VkPhysicalDeviceLimits& limits = basic.limits;
  info.maxWorkGroupInvocations = limits.maxComputeWorkGroupInvocations;
  for (int k = 0; k < 3; ++k) {
    info.maxWorkGroupSize[k] = limits.maxComputeWorkGroupSize[k];
    info.maxWorkGroupCount[k] = limits.maxComputeWorkGroupCount[k];
  }
  info.maxSharedMemoryBytes = limits.maxComputeSharedMemorySize;
  info.maxPushConstantsBytes = limits.maxPushConstantsSize;
  info.maxStorageBufferRange = limits.maxStorageBufferRange;
  info.timestampPeriod = limits.timestampPeriod;

  std::uint32_t extensionCount = 0;
  SDM_VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &extensionCount, nullptr));
  std::vector<VkExtensionProperties> extensions(extensionCount);
  SDM_VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &extensionCount, extensions.data()));
  auto hasExtension = [&](const char* name) {
    return std::any_of(extensions.begin(), extensions.end(),
                       [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
  };
  info.floatAtomics = hasExtension("VK_EXT_shader_atomic_float");

  // Driver and subgroup properties (Vulkan 1.2 / 1.1, or the driver-properties extension).
  auto driver = vkStruct<VkPhysicalDeviceDriverProperties>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES);
  auto subgroup = vkStruct<VkPhysicalDeviceSubgroupProperties>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES);
  auto properties = vkStruct<VkPhysicalDeviceProperties2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2);
  const bool hasDriverProperties = basic.apiVersion >= VK_API_VERSION_1_2 || hasExtension(VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME);
  if (basic.apiVersion >= VK_API_VERSION_1_1) {
    properties.pNext = &subgroup;
    if (hasDriverProperties) subgroup.pNext = &driver;
    vkGetPhysicalDeviceProperties2(device, &properties);
    info.subgroupSize = subgroup.subgroupSize;
    if (hasDriverProperties) {
      info.driverName = driver.driverName;
      info.driverInfo = driver.driverInfo;
    }
  }
  if (info.driverName.empty()) info.driverName = "driver " + std::to_string(basic.driverVersion);

  VkPhysicalDeviceMemoryProperties memory{};
  vkGetPhysicalDeviceMemoryProperties(device, &memory);
  for (std::uint32_t h = 0; h < memory.memoryHeapCount; ++h) {
    const bool local = memory.memoryHeaps[h].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT;
    info.heaps.push_back({memory.memoryHeaps[h].size, local});
    if (local) info.deviceLocalBytes += memory.memoryHeaps[h].size;
  }
  for (std::uint32_t t = 0; t < memory.memoryTypeCount; ++t) {
    const VkMemoryPropertyFlags flags = memory.memoryTypes[t].propertyFlags;
    const VkMemoryPropertyFlags wanted = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                         VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    // A small host-visible device-local heap (the 256 MiB BAR window of a discrete GPU) is not
    // meant for whole meshes: count it only where it is most of the device's memory.
    const VkDeviceSize heapBytes = memory.memoryHeaps[memory.memoryTypes[t].heapIndex].size;
    if ((flags & wanted) == wanted && heapBytes * 2 >= info.deviceLocalBytes) info.hostVisibleDeviceLocal = true;
  }

  std::uint32_t familyCount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &familyCount, families.data());
  info.computeQueueFamily = chooseComputeQueueFamily(families);
  if (info.computeQueueFamily) {
    const VkQueueFamilyProperties& f = families[*info.computeQueueFamily];
    info.computeQueueDedicated = !(f.queueFlags & VK_QUEUE_GRAPHICS_BIT);
    info.timestampValidBits = f.timestampValidBits;
  }
  return info;
}

std::vector<DeviceInfo> describeDevices(const Instance& instance) {
  std::vector<DeviceInfo> devices;
  const std::vector<VkPhysicalDevice> handles = instance.physicalDevices();
  for (std::uint32_t i = 0; i < handles.size(); ++i) devices.push_back(describeDevice(handles[i], i));
  return devices;
}

}  // namespace sdm::engine
