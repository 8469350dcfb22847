#include "graphics_pipeline.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "compute_device.h"
#include "device_buffer.h"
#include "offscreen_target.h"
#include "vk_check.h"

namespace sdm::engine {
namespace {

constexpr VkShaderStageFlags kPushStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

VkShaderModule makeModule(VkDevice device, std::span<const std::uint32_t> spirv) {
  auto info = vkStruct<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  SDM_VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
  return module;
}

}  // namespace

GraphicsPipeline::GraphicsPipeline(ComputeDevice& device, const OffscreenTarget& target, const GraphicsPipelineSource& source)
    : device_(device), name_(source.name), bufferCount_(source.bufferCount), pushConstantBytes_(source.pushConstantBytes) {
  device_.requireUsable();
  if (pushConstantBytes_ > device_.info().maxPushConstantsBytes)
    throw std::invalid_argument("pipeline " + name_ + ": " + std::to_string(pushConstantBytes_) +
                                " bytes of push constants exceed the limit of " + device_.info().name);
  const bool colour = target.shape().colour;
  if (colour == source.fragmentSpirv.empty())
    throw std::invalid_argument("pipeline " + name_ + ": a fragment shader is needed exactly when the target has colour");

  std::vector<VkDescriptorSetLayoutBinding> bindings(bufferCount_);
  for (std::uint32_t b = 0; b < bufferCount_; ++b)
    bindings[b] = {b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr};
  auto setInfo = vkStruct<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
  setInfo.bindingCount = bufferCount_;
  setInfo.pBindings = bindings.data();
  SDM_VK_CHECK(vkCreateDescriptorSetLayout(device_.handle(), &setInfo, nullptr, &setLayout_));

  const VkPushConstantRange range{kPushStages, 0, pushConstantBytes_};
  auto layoutInfo = vkStruct<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout_;
  layoutInfo.pushConstantRangeCount = pushConstantBytes_ > 0 ? 1 : 0;
  layoutInfo.pPushConstantRanges = &range;
  SDM_VK_CHECK(vkCreatePipelineLayout(device_.handle(), &layoutInfo, nullptr, &layout_));

  const VkShaderModule vertex = makeModule(device_.handle(), source.vertexSpirv);
  VkShaderModule fragment = VK_NULL_HANDLE;
  if (colour) {
    try {
      fragment = makeModule(device_.handle(), source.fragmentSpirv);
    } catch (...) {
      vkDestroyShaderModule(device_.handle(), vertex, nullptr);
      throw;
    }
  }
  VkPipelineShaderStageCreateInfo stages[2];
  for (VkPipelineShaderStageCreateInfo& stage : stages) {
    stage = vkStruct<VkPipelineShaderStageCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO);
    stage.pName = "main";
  }
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vertex;
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fragment;

  auto vertexInput = vkStruct<VkPipelineVertexInputStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO);
  auto assembly = vkStruct<VkPipelineInputAssemblyStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO);
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  auto viewport = vkStruct<VkPipelineViewportStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO);
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  auto raster = vkStruct<VkPipelineRasterizationStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO);
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  auto multisample = vkStruct<VkPipelineMultisampleStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO);
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  auto depth = vkStruct<VkPipelineDepthStencilStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO);
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = VK_TRUE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  VkPipelineColorBlendAttachmentState blendAttachment{};
  blendAttachment.colorWriteMask =
      VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  auto blend = vkStruct<VkPipelineColorBlendStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO);
  blend.attachmentCount = colour ? 1 : 0;
  blend.pAttachments = &blendAttachment;
  const VkDynamicState dynamicStates[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  auto dynamic = vkStruct<VkPipelineDynamicStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO);
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamicStates;

  auto info = vkStruct<VkGraphicsPipelineCreateInfo>(VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO);
  info.stageCount = colour ? 2 : 1;
  info.pStages = stages;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout_;
  info.renderPass = target.renderPass();
  info.subpass = 0;
  const VkResult result = vkCreateGraphicsPipelines(device_.handle(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_);
  vkDestroyShaderModule(device_.handle(), vertex, nullptr);
  if (fragment != VK_NULL_HANDLE) vkDestroyShaderModule(device_.handle(), fragment, nullptr);
  if (result != VK_SUCCESS) {
    vkDestroyPipelineLayout(device_.handle(), layout_, nullptr);
    vkDestroyDescriptorSetLayout(device_.handle(), setLayout_, nullptr);
    SDM_VK_CHECK(result);
  }
}

GraphicsPipeline::~GraphicsPipeline() {
  if (device_.abandoned()) return;
  vkDestroyPipeline(device_.handle(), pipeline_, nullptr);
  vkDestroyPipelineLayout(device_.handle(), layout_, nullptr);
  vkDestroyDescriptorSetLayout(device_.handle(), setLayout_, nullptr);
}

void GraphicsPipeline::draw(VkCommandBuffer commands, const OffscreenTarget& target, const Bindings& bindings, const void* push,
                            std::uint32_t pushBytes, std::uint32_t vertexCount) const {
  if (&bindings.pipeline() != this) throw std::logic_error("pipeline " + name_ + ": drawn with another pipeline's bindings");
  if (pushBytes != pushConstantBytes_)
    throw std::logic_error("pipeline " + name_ + " takes " + std::to_string(pushConstantBytes_) + " bytes of push constants, not " +
                           std::to_string(pushBytes));
  const OffscreenTargetShape& shape = target.shape();
  // Framebuffer y runs down, as image rows do: NDC y = -1 is the top row.
  const VkViewport viewport{0.0f, 0.0f, float(shape.width), float(shape.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, {shape.width, shape.height}};
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  vkCmdSetViewport(commands, 0, 1, &viewport);
  vkCmdSetScissor(commands, 0, 1, &scissor);
  const VkDescriptorSet set = bindings.set();
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
  if (pushBytes > 0) vkCmdPushConstants(commands, layout_, kPushStages, 0, pushBytes, push);
  if (vertexCount > 0) vkCmdDraw(commands, vertexCount, 1, 0, 0);
}

GraphicsPipeline::Bindings::Bindings(ComputeDevice& device, const GraphicsPipeline& pipeline) : device_(device), pipeline_(pipeline) {
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, std::max(pipeline.bufferCount(), 1u)};
  auto poolInfo = vkStruct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
  poolInfo.maxSets = 1;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &size;
  SDM_VK_CHECK(vkCreateDescriptorPool(device_.handle(), &poolInfo, nullptr, &pool_));
  const VkDescriptorSetLayout layout = pipeline.setLayout();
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

GraphicsPipeline::Bindings::~Bindings() {
  if (device_.abandoned()) return;
  vkDestroyDescriptorPool(device_.handle(), pool_, nullptr);
}

void GraphicsPipeline::Bindings::bind(std::initializer_list<const DeviceBuffer*> buffers) {
  if (buffers.size() != pipeline_.bufferCount())
    throw std::logic_error("pipeline " + pipeline_.name() + " takes " + std::to_string(pipeline_.bufferCount()) +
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
