#pragma once
// A graphics pipeline built once from embedded SPIR-V, the counterpart of ComputeKernel for
// drawing, and DrawBindings, the descriptor set that gives its vertex shader its storage buffers.
// Conventions: no vertex input (the vertex shader pulls what it needs from storage buffers
// 0..n-1 of set 0 by gl_VertexIndex), triangle lists, no culling (a face seen from behind is
// drawn, and the shaders decide what that means), a depth test keeping the nearest (LESS: of
// equal depths the first drawn stays), push constants seen by both stages, and the viewport set
// at draw time to the whole target.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>

#include "storage_buffer_set.h"

namespace sdm::engine {

class ComputeDevice;
class DeviceBuffer;
class OffscreenTarget;

struct GraphicsPipelineSource {
  std::string name;  // for messages, e.g. "render"
  std::span<const std::uint32_t> vertexSpirv;
  std::span<const std::uint32_t> fragmentSpirv;  // empty: depth only (the target has no colour)
  std::uint32_t bufferCount = 0;                 // storage buffers read by the vertex shader
  std::uint32_t pushConstantBytes = 0;
};

class GraphicsPipeline {
 public:
  /// For drawing into targets shaped like `target` (same render pass). Throws VulkanError, or
  /// std::invalid_argument when the device's limits cannot run it.
  GraphicsPipeline(ComputeDevice& device, const OffscreenTarget& target, const GraphicsPipelineSource& source);
  ~GraphicsPipeline();
  GraphicsPipeline(const GraphicsPipeline&) = delete;
  GraphicsPipeline& operator=(const GraphicsPipeline&) = delete;

  const std::string& name() const { return name_; }
  std::uint32_t bufferCount() const { return bufferCount_; }
  std::uint32_t pushConstantBytes() const { return pushConstantBytes_; }
  VkDescriptorSetLayout setLayout() const { return setLayout_; }

  class Bindings;
  /// Inside target.begin() ... end(): binds the pipeline and its buffers, pushes `push` and
  /// draws `vertexCount` vertices (three per triangle) over the whole target.
  void draw(VkCommandBuffer commands, const OffscreenTarget& target, const Bindings& bindings, const void* push,
            std::uint32_t pushBytes, std::uint32_t vertexCount) const;

 private:
  ComputeDevice& device_;
  std::string name_;
  std::uint32_t bufferCount_, pushConstantBytes_;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

/// The storage buffers one draw reads (one set per mesh drawn with the pipeline).
class GraphicsPipeline::Bindings {
 public:
  Bindings(ComputeDevice& device, const GraphicsPipeline& pipeline);

  /// Points bindings 0..n-1 at these buffers; never while a submission that uses the set runs.
  void bind(std::initializer_list<const DeviceBuffer*> buffers) { set_.bind(buffers); }
  const GraphicsPipeline& pipeline() const { return pipeline_; }
  VkDescriptorSet set() const { return set_.handle(); }

 private:
  const GraphicsPipeline& pipeline_;
  StorageBufferSet set_;
};

}  // namespace sdm::engine
