#include "graphics_pipeline.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "compute_device.h"
#include "offscreen_target.h"
#include "vk_check.h"

namespace sdm::engine {
namespace {

constexpr VkShaderStageFlags kPushStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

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

  setLayout_ = createStorageBufferSetLayout(device_.handle(), bufferCount_, VK_SHADER_STAGE_VERTEX_BIT);
  layout_ = createPipelineLayout(device_.handle(), setLayout_, kPushStages, pushConstantBytes_);

  const VkShaderModule vertex = createShaderModule(device_.handle(), source.vertexSpirv);
  VkShaderModule fragment = VK_NULL_HANDLE;
  if (colour) {
    try {
      fragment = createShaderModule(device_.handle(), source.fragmentSpirv);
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

GraphicsPipeline::Bindings::Bindings(ComputeDevice& device, const GraphicsPipeline& pipeline)
    : pipeline_(pipeline), set_(device, pipeline.setLayout(), pipeline.bufferCount(), "pipeline " + pipeline.name()) {}

}  // namespace sdm::engine
