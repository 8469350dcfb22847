#pragma once
// What compute kernels and graphics pipelines share: their storage buffers are bindings 0..n-1
// of descriptor set 0, with optional push constants, and each use with its own buffers gets one
// descriptor set from a pool of its own (StorageBufferSet).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>

namespace sdm::engine {

class ComputeDevice;
class DeviceBuffer;

/// The set layout of `count` storage buffers seen by `stages`.
VkDescriptorSetLayout createStorageBufferSetLayout(VkDevice device, std::uint32_t count, VkShaderStageFlags stages);
/// A pipeline layout of that one set and `pushBytes` of push constants (none when 0) for `pushStages`.
VkPipelineLayout createPipelineLayout(VkDevice device, VkDescriptorSetLayout setLayout, VkShaderStageFlags pushStages,
                                      std::uint32_t pushBytes);
/// A shader module from SPIR-V (destroyed by the caller once the pipeline exists).
VkShaderModule createShaderModule(VkDevice device, std::span<const std::uint32_t> spirv);

class StorageBufferSet {
 public:
  /// One set of `layout`, which holds `count` buffers of the pipeline named `owner` (for messages).
  StorageBufferSet(ComputeDevice& device, VkDescriptorSetLayout layout, std::uint32_t count, std::string owner);
  ~StorageBufferSet();
  StorageBufferSet(const StorageBufferSet&) = delete;
  StorageBufferSet& operator=(const StorageBufferSet&) = delete;

  /// Points bindings 0..n-1 at these buffers (exactly `count` of them). Call it before recording,
  /// after any buffer may have grown; never while a submission that uses the set is running.
  void bind(std::initializer_list<const DeviceBuffer*> buffers);
  VkDescriptorSet handle() const { return set_; }

 private:
  ComputeDevice& device_;
  std::uint32_t count_;
  std::string owner_;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace sdm::engine
