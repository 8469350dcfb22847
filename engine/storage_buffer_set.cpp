#include "storage_buffer_set.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "compute_device.h"
#include "device_buffer.h"
#include "vk_check.h"

namespace sdm::engine {

VkDescriptorSetLayout createStorageBufferSetLayout(VkDevice device, std::uint32_t count, VkShaderStageFlags stages) {
  std::vector<VkDescriptorSetLayoutBinding> bindings(count);
  for (std::uint32_t b = 0; b < count; ++b) bindings[b] = {b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr};
  auto info = vkStruct<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
  info.bindingCount = count;
  info.pBindings = bindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  SDM_VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
  return layout;
}

VkPipelineLayout createPipelineLayout(VkDevice device, VkDescriptorSetLayout setLayout, VkShaderStageFlags pushStages,
                                      std::uint32_t pushBytes) {
  const VkPushConstantRange range{pushStages, 0, pushBytes};
  auto info = vkStruct<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
  info.setLayoutCount = 1;
  info.pSetLayouts = &setLayout;
  info.pushConstantRangeCount = pushBytes > 0 ? 1 : 0;
  info.pPushConstantRanges = &range;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  SDM_VK_CHECK(vkCreatePipelineLayout(device, &info, nullptr, &layout));
  return layout;
}

VkShaderModule createShaderModule(VkDevice device, std::span<const std::uint32_t> spirv) {
  auto info = vkStruct<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  SDM_VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
  return module;
}

StorageBufferSet::StorageBufferSet(ComputeDevice& device, VkDescriptorSetLayout layout, std::uint32_t count, std::string owner)
    : device_(device), count_(count), owner_(std::move(owner)) {
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, std::max(count, 1u)};
  auto poolInfo = vkStruct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
  poolInfo.maxSets = 1;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &size;
  SDM_VK_CHECK(vkCreateDescriptorPool(device_.handle(), &poolInfo, nullptr, &pool_));
  auto allocation = vkStruct<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
  allocation.descriptorPool = pool_;
  allocation.descriptorSetCount = 1;
  allocation.pSetLayouts = &layout;
  const VkResult result = vkAllocateDescriptorSets(device_.handle(), &allocation, &set_);
  if (result != VK_SUCCESS) {
    vkDestroyDescriptorPool(device_.handle(), pool_, nullptr);
    SDM_VK_CHECK(result);
  }
}

StorageBufferSet::~StorageBufferSet() {
  if (device_.abandoned()) return;  // the hung device may still read it
  vkDestroyDescriptorPool(device_.handle(), pool_, nullptr);
}

void StorageBufferSet::bind(std::initializer_list<const DeviceBuffer*> buffers) {
  if (buffers.size() != count_)
    throw std::logic_error(owner_ + " takes " + std::to_string(count_) + " buffers, not " + std::to_string(buffers.size()));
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
