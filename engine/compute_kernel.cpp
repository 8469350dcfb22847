#include "compute_kernel.h"

#include <algorithm>
#include <stdexcept>

#include "compute_device.h"
#include "storage_buffer_set.h"
#include "vk_check.h"

namespace sdm::engine {

ComputeKernel::ComputeKernel(ComputeDevice& device, const KernelSource& source)
    : device_(device), name_(source.name), groupSize_(source.groupSize), bufferCount_(source.bufferCount),
      pushConstantBytes_(source.pushConstantBytes) {
  device_.requireUsable();
  const DeviceInfo& info = device_.info();
  if (groupSize_ == 0 || groupSize_ > info.maxWorkGroupSize[0] || groupSize_ > info.maxWorkGroupInvocations)
    throw std::invalid_argument("kernel " + name_ + ": a workgroup of " + std::to_string(groupSize_) +
                                " invocations exceeds the limits of " + info.name);
  if (pushConstantBytes_ > info.maxPushConstantsBytes)
    throw std::invalid_argument("kernel " + name_ + ": " + std::to_string(pushConstantBytes_) +
                                " bytes of push constants exceed the limit of " + info.name);

  setLayout_ = createStorageBufferSetLayout(device_.handle(), bufferCount_, VK_SHADER_STAGE_COMPUTE_BIT);
  layout_ = createPipelineLayout(device_.handle(), setLayout_, VK_SHADER_STAGE_COMPUTE_BIT, pushConstantBytes_);
  const VkShaderModule module = createShaderModule(device_.handle(), source.spirv);

  // Specialization: constant 0 is the workgroup size, then the kernel's own.
  std::vector<std::uint32_t> values{groupSize_};
  std::vector<VkSpecializationMapEntry> entries{{0, 0, sizeof(std::uint32_t)}};
  for (const SpecializationConstant& c : source.constants) {
    entries.push_back({c.id, std::uint32_t(values.size() * sizeof(std::uint32_t)), sizeof(std::uint32_t)});
    values.push_back(c.value);
  }
  VkSpecializationInfo specialization{};
  specialization.mapEntryCount = std::uint32_t(entries.size());
  specialization.pMapEntries = entries.data();
  specialization.dataSize = values.size() * sizeof(std::uint32_t);
  specialization.pData = values.data();

  auto pipelineInfo = vkStruct<VkComputePipelineCreateInfo>(VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO);
  pipelineInfo.stage = vkStruct<VkPipelineShaderStageCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO);
  pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  pipelineInfo.stage.module = module;
  pipelineInfo.stage.pName = "main";
  pipelineInfo.stage.pSpecializationInfo = &specialization;
  pipelineInfo.layout = layout_;
  const VkResult result = vkCreateComputePipelines(device_.handle(), VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline_);
  vkDestroyShaderModule(device_.handle(), module, nullptr);
  SDM_VK_CHECK(result);
}

ComputeKernel::~ComputeKernel() {
  if (device_.abandoned()) return;
  vkDestroyPipeline(device_.handle(), pipeline_, nullptr);
  vkDestroyPipelineLayout(device_.handle(), layout_, nullptr);
  vkDestroyDescriptorSetLayout(device_.handle(), setLayout_, nullptr);
}

KernelBindings::KernelBindings(ComputeDevice& device, const ComputeKernel& kernel)
    : kernel_(kernel), set_(device, kernel.setLayout(), kernel.bufferCount(), "kernel " + kernel.name()) {}

}  // namespace sdm::engine
