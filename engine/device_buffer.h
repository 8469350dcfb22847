#pragma once
// Storage buffers (Kompute's "Tensor"). With host-visible buffers (a CPU device or unified
// memory) the buffer's own memory is mapped and uploads and downloads are memory copies; else the
// buffer is device-local and a host-visible staging twin of the same size carries the copies,
// which CommandSequence records. TypedBuffer<T> counts in elements and grows by reallocating.
#include <vulkan/vulkan.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <span>
#include <string>

namespace sdm::engine {

class ComputeDevice;

enum class BufferUsage {
  Storage,             // read and written by kernels
  StorageAndIndirect,  // also holds VkDispatchIndirectCommand arguments
};

class DeviceBuffer {
 public:
  /// A buffer of at least `bytes` (at least 4) named `name` for error messages.
  DeviceBuffer(ComputeDevice& device, VkDeviceSize bytes, std::string name, BufferUsage usage = BufferUsage::Storage);
  ~DeviceBuffer();
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize bytes() const { return bytes_; }
  const std::string& name() const { return name_; }
  /// The buffer's own memory, mapped (host-visible strategy), or nullptr.
  std::byte* mapped() const { return mapped_; }

  /// The staging twin (device-local strategy), created on first use.
  VkBuffer staging();
  std::byte* stagingMapped();

 private:
  struct Allocation {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    std::byte* mapped = nullptr;
  };
  Allocation allocate(VkBufferUsageFlags usage, VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred, bool map,
                      const char* role);
  void release(Allocation& allocation);

  ComputeDevice& device_;
  std::string name_;
  VkDeviceSize bytes_;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  std::byte* mapped_ = nullptr;
  Allocation staging_;
};

/// A buffer of T elements that grows on demand. Growing reallocates: the contents are lost and
/// the VkBuffer changes, so kernels are bound again before each recording (KernelBindings::bind).
template <typename T>
class TypedBuffer {
 public:
  TypedBuffer(ComputeDevice& device, std::string name, BufferUsage usage = BufferUsage::Storage)
      : device_(device), name_(std::move(name)), usage_(usage) {}

  /// Room for `count` elements; returns true when it had to reallocate.
  bool reserve(std::size_t count) {
    if (buffer_ && count <= capacity_) return false;
    const std::size_t grown = std::max<std::size_t>({count, capacity_ + capacity_ / 2, 64});
    buffer_.reset();  // free first: the old and the new buffer need not fit together
    buffer_ = std::make_unique<DeviceBuffer>(device_, VkDeviceSize(grown * sizeof(T)), name_, usage_);
    capacity_ = grown;
    return true;
  }
  std::size_t capacity() const { return capacity_; }
  DeviceBuffer& buffer() { return *buffer_; }
  const DeviceBuffer& buffer() const { return *buffer_; }
  static constexpr VkDeviceSize bytes(std::size_t count) { return VkDeviceSize(count * sizeof(T)); }

 private:
  ComputeDevice& device_;
  std::string name_;
  BufferUsage usage_;
  std::unique_ptr<DeviceBuffer> buffer_;
  std::size_t capacity_ = 0;
};

}  // namespace sdm::engine
