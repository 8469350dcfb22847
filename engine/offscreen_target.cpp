#include "offscreen_target.h"

#include <stdexcept>
#include <string>

#include "compute_device.h"
#include "device_buffer.h"
#include "vk_check.h"

namespace sdm::engine {
namespace {

void requireFormat(const ComputeDevice& device, VkFormat format, VkFormatFeatureFlags needed, const char* what) {
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(device.info().handle, format, &properties);
  if ((properties.optimalTilingFeatures & needed) != needed)
    throw VulkanError(device.info().name + " cannot draw into and copy from a " + what + " image", VK_ERROR_FORMAT_NOT_SUPPORTED);
}

}  // namespace

OffscreenTarget::OffscreenTarget(ComputeDevice& device, const OffscreenTargetShape& shape) : device_(device), shape_(shape) {
  device_.requireUsable();
  if (shape_.width == 0 || shape_.height == 0) throw VulkanError("an offscreen target needs at least one pixel", VK_ERROR_INITIALIZATION_FAILED);
  requireFormat(device_, kOffscreenDepthFormat, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT,
                "32-bit float depth");
  if (shape_.colour)
    requireFormat(device_, kOffscreenColourFormat, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT,
                  "32-bit float RGBA");
  try {
    if (shape_.colour)
      colour_ = makeAttachment(kOffscreenColourFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                               VK_IMAGE_ASPECT_COLOR_BIT);
    depth_ = makeAttachment(kOffscreenDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                            VK_IMAGE_ASPECT_DEPTH_BIT);
    makeRenderPass();
    const VkImageView views[2] = {colour_.view, depth_.view};
    auto info = vkStruct<VkFramebufferCreateInfo>(VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO);
    info.renderPass = renderPass_;
    info.attachmentCount = shape_.colour ? 2 : 1;
    info.pAttachments = shape_.colour ? views : views + 1;
    info.width = shape_.width;
    info.height = shape_.height;
    info.layers = 1;
    SDM_VK_CHECK(vkCreateFramebuffer(device_.handle(), &info, nullptr, &framebuffer_));
  } catch (...) {
    if (renderPass_ != VK_NULL_HANDLE) vkDestroyRenderPass(device_.handle(), renderPass_, nullptr);
    release(depth_);
    release(colour_);
    throw;
  }
}

OffscreenTarget::~OffscreenTarget() {
  if (device_.abandoned()) return;  // the hung device may still draw into them
  vkDestroyFramebuffer(device_.handle(), framebuffer_, nullptr);
  vkDestroyRenderPass(device_.handle(), renderPass_, nullptr);
  release(depth_);
  release(colour_);
}

OffscreenTarget::Attachment OffscreenTarget::makeAttachment(VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect) {
  Attachment a;
  auto info = vkStruct<VkImageCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO);
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {shape_.width, shape_.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  SDM_VK_CHECK(vkCreateImage(device_.handle(), &info, nullptr, &a.image));
  try {
    VkMemoryRequirements needs{};
    vkGetImageMemoryRequirements(device_.handle(), a.image, &needs);
    auto allocation = vkStruct<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
    allocation.allocationSize = needs.size;
    allocation.memoryTypeIndex = device_.memoryType(needs.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    const VkResult result = vkAllocateMemory(device_.handle(), &allocation, nullptr, &a.memory);
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
      throw VulkanError("out of memory for a " + std::to_string(shape_.width) + "x" + std::to_string(shape_.height) +
                            " offscreen image on " + device_.info().name + " (" + resultName(result) + ")",
                        result);
    SDM_VK_CHECK(result);
    SDM_VK_CHECK(vkBindImageMemory(device_.handle(), a.image, a.memory, 0));
    auto viewInfo = vkStruct<VkImageViewCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO);
    viewInfo.image = a.image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format;
    viewInfo.subresourceRange = {aspect, 0, 1, 0, 1};
    SDM_VK_CHECK(vkCreateImageView(device_.handle(), &viewInfo, nullptr, &a.view));
  } catch (...) {
    release(a);
    throw;
  }
  return a;
}

void OffscreenTarget::release(Attachment& a) {
  if (a.view != VK_NULL_HANDLE) vkDestroyImageView(device_.handle(), a.view, nullptr);
  if (a.image != VK_NULL_HANDLE) vkDestroyImage(device_.handle(), a.image, nullptr);
  if (a.memory != VK_NULL_HANDLE) vkFreeMemory(device_.handle(), a.memory, nullptr);
  a = {};
}

void OffscreenTarget::makeRenderPass() {
  // Cleared on load (nothing earlier is kept: UNDEFINED), stored, and left in TRANSFER_SRC for the copies.
  VkAttachmentDescription colour{};
  colour.format = kOffscreenColourFormat;
  colour.samples = VK_SAMPLE_COUNT_1_BIT;
  colour.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  colour.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  colour.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  colour.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  colour.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  VkAttachmentDescription depth = colour;
  depth.format = kOffscreenDepthFormat;
  const VkAttachmentDescription attachments[2] = {colour, depth};

  const std::uint32_t depthIndex = shape_.colour ? 1 : 0;
  const VkAttachmentReference colourReference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference depthReference{depthIndex, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = shape_.colour ? 1 : 0;
  subpass.pColorAttachments = shape_.colour ? &colourReference : nullptr;
  subpass.pDepthStencilAttachment = &depthReference;

  constexpr VkPipelineStageFlags attachmentStages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                    VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                                    VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  constexpr VkAccessFlags attachmentWrites = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  VkSubpassDependency dependencies[2]{};
  // WAR: the clear (and the layout change before it) overwrites what the previous view's copy
  // read; ordering after the copy's transfer stage resolves it.
  dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  dependencies[0].dstSubpass = 0;
  dependencies[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dependencies[0].dstStageMask = attachmentStages;
  dependencies[0].srcAccessMask = 0;
  dependencies[0].dstAccessMask = attachmentWrites | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
  // RAW: the copies read what the draws wrote (after the change to TRANSFER_SRC layout).
  dependencies[1].srcSubpass = 0;
  dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  dependencies[1].srcStageMask = attachmentStages;
  dependencies[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dependencies[1].srcAccessMask = attachmentWrites;
  dependencies[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;

  auto info = vkStruct<VkRenderPassCreateInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO);
  info.attachmentCount = shape_.colour ? 2 : 1;
  info.pAttachments = shape_.colour ? attachments : attachments + 1;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 2;
  info.pDependencies = dependencies;
  SDM_VK_CHECK(vkCreateRenderPass(device_.handle(), &info, nullptr, &renderPass_));
}

void OffscreenTarget::begin(VkCommandBuffer commands, const float (&clearColour)[4]) const {
  VkClearValue clears[2]{};
  for (int i = 0; i < 4; ++i) clears[0].color.float32[i] = clearColour[i];
  clears[1].depthStencil = {1.0f, 0};
  auto info = vkStruct<VkRenderPassBeginInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO);
  info.renderPass = renderPass_;
  info.framebuffer = framebuffer_;
  info.renderArea = {{0, 0}, {shape_.width, shape_.height}};
  info.clearValueCount = shape_.colour ? 2 : 1;
  info.pClearValues = shape_.colour ? clears : clears + 1;
  vkCmdBeginRenderPass(commands, &info, VK_SUBPASS_CONTENTS_INLINE);
}

void OffscreenTarget::end(VkCommandBuffer commands) const { vkCmdEndRenderPass(commands); }

void OffscreenTarget::copy(VkCommandBuffer commands, VkImage image, VkImageAspectFlags aspect, const DeviceBuffer& buffer,
                           VkDeviceSize offset) const {
  VkBufferImageCopy region{};
  region.bufferOffset = offset;
  region.imageSubresource = {aspect, 0, 0, 1};
  region.imageExtent = {shape_.width, shape_.height, 1};
  vkCmdCopyImageToBuffer(commands, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.handle(), 1, &region);
}

void OffscreenTarget::copyColourTo(VkCommandBuffer commands, const DeviceBuffer& buffer, VkDeviceSize offset) const {
  if (!shape_.colour) throw std::logic_error("copyColourTo on a depth-only offscreen target");
  copy(commands, colour_.image, VK_IMAGE_ASPECT_COLOR_BIT, buffer, offset);
}

void OffscreenTarget::copyDepthTo(VkCommandBuffer commands, const DeviceBuffer& buffer, VkDeviceSize offset) const {
  copy(commands, depth_.image, VK_IMAGE_ASPECT_DEPTH_BIT, buffer, offset);
}

}  // namespace sdm::engine
