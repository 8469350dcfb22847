#pragma once
// A compute pipeline built once from embedded SPIR-V (Kompute's "Algorithm"), and the
// descriptor set that binds its storage buffers (KernelBindings; one per use of the kernel with
// a different set of buffers). Conventions every kernel follows: its buffers are bindings
// 0..n-1 of set 0, in the order bind() takes them; specialization constant 0 is the workgroup
// size (local_size_x_id = 0); sizes and budgets are further specialization constants.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "storage_buffer_set.h"

namespace sdm::engine {

class ComputeDevice;
class DeviceBuffer;

struct SpecializationConstant {
  std::uint32_t id;
  std::uint32_t value;
};

struct KernelSource {
  std::string name;  // for messages, e.g. "winner_search"
  std::span<const std::uint32_t> spirv;
  std::uint32_t bufferCount = 0;
  std::uint32_t pushConstantBytes = 0;
  std::uint32_t groupSize = 64;                       // specialization constant 0
  std::vector<SpecializationConstant> constants;      // ids 1 and up
};

class ComputeKernel {
 public:
  /// Throws VulkanError, or std::invalid_argument when the device's limits cannot run it.
  ComputeKernel(ComputeDevice& device, const KernelSource& source);
  ~ComputeKernel();
  ComputeKernel(const ComputeKernel&) = delete;
  ComputeKernel& operator=(const ComputeKernel&) = delete;

  const std::string& name() const { return name_; }
  std::uint32_t groupSize() const { return groupSize_; }
  std::uint32_t bufferCount() const { return bufferCount_; }
  std::uint32_t pushConstantBytes() const { return pushConstantBytes_; }
  VkPipeline pipeline() const { return pipeline_; }
  VkPipelineLayout layout() const { return layout_; }
  VkDescriptorSetLayout setLayout() const { return setLayout_; }

 private:
  ComputeDevice& device_;
  std::string name_;
  std::uint32_t groupSize_, bufferCount_, pushConstantBytes_;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

class KernelBindings {
 public:
  KernelBindings(ComputeDevice& device, const ComputeKernel& kernel);

  /// Points bindings 0..n-1 at these buffers. Call it before recording a dispatch, after any
  /// buffer may have grown; never while a submission that uses the set is running.
  void bind(std::initializer_list<const DeviceBuffer*> buffers) { set_.bind(buffers); }
  const ComputeKernel& kernel() const { return kernel_; }
  VkDescriptorSet set() const { return set_.handle(); }

 private:
  const ComputeKernel& kernel_;
  StorageBufferSet set_;
};

}  // namespace sdm::engine
