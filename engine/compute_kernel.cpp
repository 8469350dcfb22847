#include "compute_kernel.h"

#include <algorithm>
#include <stdexcept>

#include "compute_device.h"
#include "device_buffer.h"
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

  std::vector<VkDescriptorSetLayoutBinding> bindings(bufferCount_);
  for (std::uint32_t b = 0; b < bufferCount_; ++b)
    bindings[b] = {b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  auto setInfo = vkStruct<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
  setInfo.bindingCount = bufferCount_;
  setInfo.pBindings = bindings.data();
  SDM_VK_CHECK(vkCreateDescriptorSetLayout(device_.handle(), &setInfo, nullptr, &setLayout_));

  const VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes_};
  auto layoutInfo = vkStruct<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout_;
  layoutInfo.pushConstantRangeCount = pushConstantBytes_ > 0 ? 1 : 0;
  layoutInfo.pPushConstantRanges = &range;
  SDM_VK_CHECK(vkCreatePipelineLayout(device_.handle(), &layoutInfo, nullptr, &layout_));

  auto moduleInfo = vkStruct<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
  moduleInfo.codeSize = source.spirv.size_bytes();
  moduleInfo.pCode = source.spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  SDM_VK_CHECK(vkCreateShaderModule(device_.handle(), &moduleInfo, nullptr, &module));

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

KernelBindings::KernelBindings(ComputeDevice& device, const ComputeKernel& kernel) : device_(device), kernel_(kernel) {
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, std::max(kernel.bufferCount(), 1u)};
  auto poolInfo = vkStruct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
  poolInfo.maxSets = 1;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &size;
  SDM_VK_CHECK(vkCreateDescriptorPool(device_.handle(), &poolInfo, nullptr, &pool_));
  const VkDescriptorSetLayout layout = kernel.setLayout();
  auto allocation = vkStruct<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
  allocation.descriptorPool = pool_;
  allocation.descriptorSetCount = 1;
  allocation.pSetLayouts = &layout;
  SDM_VK_CHECK(vkAllocateDescriptorSets(device_.handle(), &allocation, &set_));
}

KernelBindings::~KernelBindings() {
  if (device_.abandoned()) return;
  vkDestroyDescriptorPool(device_.handle(), pool_, nullptr);
}

void KernelBindings::bind(std::initializer_list<const DeviceBuffer*> buffers) {
  if (buffers.size() != kernel_.bufferCount())
    throw std::logic_error("kernel " + kernel_.name() + " takes " + std::to_string(kernel_.bufferCount()) +
                           " buffers, not " + std::to_string(buffers.size()));
  std::vector<VkDescriptorBufferInfo> infos;
  infos.reserve(buffers.size());
  for (const DeviceBuffer* b : buffers) infos.push_back({b->handle(), 0, VK_WHOLE_SIZE});
  std::vector<VkWriteDescriptorSet> writes(buffers.size());
  for (std::uint32_t i = 0; i < writes.size(); ++i) {
    writes[i] = vkStruct<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
    writes[i].dstSet = set_;
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device_.handle(), std::uint32_t(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace sdm::engine
