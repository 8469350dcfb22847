#include "device_buffer.h"

#include "compute_device.h"
#include "vk_check.h"

namespace sdm::engine {

DeviceBuffer::DeviceBuffer(ComputeDevice& device, VkDeviceSize bytes, std::string name, BufferUsage usage)
    : device_(device), name_(std::move(name)), bytes_(std::max<VkDeviceSize>(bytes, 4)) {
  device_.requireUsable();
  VkBufferUsageFlags flags = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  if (usage == BufferUsage::StorageAndIndirect) flags |= VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
  const bool hostVisible = device_.hostVisibleBuffers();
  const VkMemoryPropertyFlags coherent = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  // Host-visible: prefer cached memory, read back by the host; device-local: the GPU's own memory.
  const Allocation own = hostVisible
                             ? allocate(flags, coherent, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT, true, "")
                             : allocate(flags, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, false, "");
  buffer_ = own.buffer;
  memory_ = own.memory;
  mapped_ = own.mapped;
}

DeviceBuffer::~DeviceBuffer() {
  if (device_.abandoned()) return;  // the hung device may still use it
  release(staging_);
  Allocation own{buffer_, memory_, mapped_};
  release(own);
}

DeviceBuffer::Allocation DeviceBuffer::allocate(VkBufferUsageFlags usage, VkMemoryPropertyFlags required,
                                                VkMemoryPropertyFlags preferred, bool map, const char* role) {
  Allocation a;
  auto info = vkStruct<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
  info.size = bytes_;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  SDM_VK_CHECK(vkCreateBuffer(device_.handle(), &info, nullptr, &a.buffer));
  try {
    VkMemoryRequirements needs{};
    vkGetBufferMemoryRequirements(device_.handle(), a.buffer, &needs);
    auto allocation = vkStruct<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
    allocation.allocationSize = needs.size;
    allocation.memoryTypeIndex = device_.memoryType(needs.memoryTypeBits, required, preferred);
    const VkResult result = vkAllocateMemory(device_.handle(), &allocation, nullptr, &a.memory);
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
      throw VulkanError("out of memory for the " + std::to_string(bytes_) + "-byte " + role + "buffer '" + name_ + "' on " +
                            device_.info().name + " (" + resultName(result) + ")",
                        result);
    SDM_VK_CHECK(result);
    SDM_VK_CHECK(vkBindBufferMemory(device_.handle(), a.buffer, a.memory, 0));
    if (map) {
      void* data = nullptr;
      SDM_VK_CHECK(vkMapMemory(device_.handle(), a.memory, 0, VK_WHOLE_SIZE, 0, &data));
      a.mapped = static_cast<std::byte*>(data);
    }
  } catch (...) {
    release(a);
    throw;
  }
  return a;
}

void DeviceBuffer::release(Allocation& a) {
  if (a.mapped) vkUnmapMemory(device_.handle(), a.memory);
  if (a.buffer != VK_NULL_HANDLE) vkDestroyBuffer(device_.handle(), a.buffer, nullptr);
  if (a.memory != VK_NULL_HANDLE) vkFreeMemory(device_.handle(), a.memory, nullptr);
  a = {};
}

VkBuffer DeviceBuffer::staging() {
  if (staging_.buffer == VK_NULL_HANDLE)
    staging_ = allocate(VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                        VK_MEMORY_PROPERTY_HOST_CACHED_BIT, true, "staging ");
  return staging_.buffer;
}

std::byte* DeviceBuffer::stagingMapped() {
  staging();
  return staging_.mapped;
}

}  // namespace sdm::engine
