#include "command_sequence.h"

#include <cstring>
#include <stdexcept>

#include "compute_device.h"
#include "compute_kernel.h"
#include "vk_check.h"

namespace sdm::engine {
namespace {

struct BarrierScopes {
  VkPipelineStageFlags srcStage, dstStage;
  VkAccessFlags srcAccess, dstAccess;
};

BarrierScopes scopesOf(Hazard hazard) {
  constexpr VkPipelineStageFlags compute = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
  constexpr VkPipelineStageFlags transfer = VK_PIPELINE_STAGE_TRANSFER_BIT;
  constexpr VkAccessFlags shaderAll = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  switch (hazard) {
    case Hazard::ComputeWriteComputeRead: return {compute, compute, VK_ACCESS_SHADER_WRITE_BIT, shaderAll};
    case Hazard::ComputeReadComputeWrite: return {compute, compute, 0, 0};  // ordering alone resolves WAR
    case Hazard::ComputeWriteIndirectRead:
      return {compute, VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT | compute, VK_ACCESS_SHADER_WRITE_BIT,
              VK_ACCESS_INDIRECT_COMMAND_READ_BIT | shaderAll};
    case Hazard::TransferWriteComputeRead: return {transfer, compute, VK_ACCESS_TRANSFER_WRITE_BIT, shaderAll};
    case Hazard::ComputeReadTransferWrite:
      return {compute, transfer, VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT};
    case Hazard::TransferWriteVertexRead:
      return {transfer, VK_PIPELINE_STAGE_VERTEX_SHADER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT};
  }
  throw std::logic_error("unknown hazard");
}

void memoryBarrier(VkCommandBuffer commands, const BarrierScopes& s) {
  auto barrier = vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
  barrier.srcAccessMask = s.srcAccess;
  barrier.dstAccessMask = s.dstAccess;
  vkCmdPipelineBarrier(commands, s.srcStage, s.dstStage, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

}  // namespace

CommandSequence::CommandSequence(ComputeDevice& device, std::uint32_t timerCapacity)
    : device_(device), timerCapacity_(timerCapacity) {
  device_.requireUsable();
  auto allocation = vkStruct<VkCommandBufferAllocateInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO);
  allocation.commandPool = device_.commandPool();
  allocation.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocation.commandBufferCount = 1;
  SDM_VK_CHECK(vkAllocateCommandBuffers(device_.handle(), &allocation, &commands_));
  auto fenceInfo = vkStruct<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
  SDM_VK_CHECK(vkCreateFence(device_.handle(), &fenceInfo, nullptr, &fence_));
  if (device_.timestampsSupported() && timerCapacity_ > 0) {
    auto poolInfo = vkStruct<VkQueryPoolCreateInfo>(VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO);
    poolInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
    poolInfo.queryCount = 2 * timerCapacity_;
    SDM_VK_CHECK(vkCreateQueryPool(device_.handle(), &poolInfo, nullptr, &queryPool_));
  }
}

CommandSequence::~CommandSequence() {
  if (device_.abandoned()) return;  // the hung device may still be executing these
  if (queryPool_ != VK_NULL_HANDLE) vkDestroyQueryPool(device_.handle(), queryPool_, nullptr);
  vkDestroyFence(device_.handle(), fence_, nullptr);
  vkFreeCommandBuffers(device_.handle(), device_.commandPool(), 1, &commands_);
}

void CommandSequence::requireRecording(const char* what) const {
  if (!recording_) throw std::logic_error(std::string("CommandSequence::") + what + " outside begin() ... submitAndWait()");
}

void CommandSequence::begin() {
  device_.requireUsable();
  if (recording_) throw std::logic_error("CommandSequence::begin while recording");
  SDM_VK_CHECK(vkResetCommandBuffer(commands_, 0));
  auto info = vkStruct<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  SDM_VK_CHECK(vkBeginCommandBuffer(commands_, &info));
  recording_ = true;
  dispatched_ = downloads_ = submitted_ = false;
  timerLabels_.clear();
  timerOpen_ = false;
  if (queryPool_ != VK_NULL_HANDLE) vkCmdResetQueryPool(commands_, queryPool_, 0, 2 * timerCapacity_);
  // The fence said the earlier submissions finished; this barrier also makes their writes
  // (kernels and copies) visible to everything this one records.
  memoryBarrier(commands_, {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                            VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                            VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT,
                            VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                                VK_ACCESS_TRANSFER_WRITE_BIT});
}

void CommandSequence::upload(DeviceBuffer& buffer, const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
  requireRecording("upload");
  if (bytes == 0) return;
  if (offset + bytes > buffer.bytes())
    throw std::logic_error("upload of " + std::to_string(bytes) + " bytes overflows buffer '" + buffer.name() + "'");
  // A mapped buffer is written now, not in command order, and a staging copy is covered by the
  // barrier before the first dispatch: either way uploads must precede every dispatch.
  if (dispatched_) throw std::logic_error("upload to '" + buffer.name() + "' after a dispatch of the same sequence");
  if (buffer.mapped()) {
    std::memcpy(buffer.mapped() + offset, data, bytes);
    return;  // vkQueueSubmit makes host writes made before it visible to the device
  }
  std::memcpy(buffer.stagingMapped() + offset, data, bytes);
  const VkBufferCopy region{offset, offset, bytes};
  vkCmdCopyBuffer(commands_, buffer.staging(), buffer.handle(), 1, &region);
  // Copies from staging happen before the kernels that read them: dispatch() ends the uploads
  // with a TransferWriteComputeRead barrier.
}

void CommandSequence::fill(DeviceBuffer& buffer, std::uint32_t value, VkDeviceSize bytes, VkDeviceSize offset) {
  requireRecording("fill");
  if (bytes == 0) return;
  vkCmdFillBuffer(commands_, buffer.handle(), offset, bytes, value);
}

void CommandSequence::bindForDispatch(const KernelBindings& bindings, const void* push, std::uint32_t pushBytes) {
  requireRecording("dispatch");
  const ComputeKernel& kernel = bindings.kernel();
  if (pushBytes != kernel.pushConstantBytes())
    throw std::logic_error("kernel " + kernel.name() + " takes " + std::to_string(kernel.pushConstantBytes()) +
                           " bytes of push constants, not " + std::to_string(pushBytes));
  if (!dispatched_) {
    // The first dispatch reads what the uploads (staging copies) and fills wrote.
    memoryBarrier(commands_, scopesOf(Hazard::TransferWriteComputeRead));
    dispatched_ = true;
  }
  vkCmdBindPipeline(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.pipeline());
  const VkDescriptorSet set = bindings.set();
  vkCmdBindDescriptorSets(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.layout(), 0, 1, &set, 0, nullptr);
  if (pushBytes > 0) vkCmdPushConstants(commands_, kernel.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, pushBytes, push);
}

void CommandSequence::dispatch(const KernelBindings& bindings, const void* push, std::uint32_t pushBytes,
                               std::uint32_t invocations) {
  bindForDispatch(bindings, push, pushBytes);
  if (invocations == 0) return;
  const std::uint32_t size = bindings.kernel().groupSize();
  const std::uint32_t groups = invocations / size + (invocations % size != 0);
  const std::uint32_t maxX = device_.info().maxWorkGroupCount[0];
  // Past maxComputeWorkGroupCount[0], rows of maxX groups along y (kernels use linearInvocationIndex).
  const std::uint32_t x = std::min(groups, maxX), y = groups / x + (groups % x != 0);
  vkCmdDispatch(commands_, x, y, 1);
}

void CommandSequence::dispatchGroups(const KernelBindings& bindings, const void* push, std::uint32_t pushBytes,
                                     std::uint32_t groups) {
  bindForDispatch(bindings, push, pushBytes);
  if (groups > device_.info().maxWorkGroupCount[0])
    throw std::logic_error("kernel " + bindings.kernel().name() + ": too many workgroups");
  if (groups > 0) vkCmdDispatch(commands_, groups, 1, 1);
}

void CommandSequence::dispatchIndirect(const KernelBindings& bindings, const void* push, std::uint32_t pushBytes,
                                       const DeviceBuffer& arguments, VkDeviceSize offset) {
  bindForDispatch(bindings, push, pushBytes);
  vkCmdDispatchIndirect(commands_, arguments.handle(), offset);
}

void CommandSequence::barrier(Hazard hazard) {
  requireRecording("barrier");
  memoryBarrier(commands_, scopesOf(hazard));
}

VkCommandBuffer CommandSequence::recordingBuffer() const {
  requireRecording("recordingBuffer");
  return commands_;
}

void CommandSequence::download(DeviceBuffer& buffer, VkDeviceSize bytes, VkDeviceSize offset) {
  requireRecording("download");
  if (bytes == 0) return;
  downloads_ = true;
  if (buffer.mapped()) return;  // read in place after the final host barrier
  // The copy reads what kernels and earlier copies wrote.
  memoryBarrier(commands_, {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                            VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT});
  const VkBufferCopy region{offset, offset, bytes};
  vkCmdCopyBuffer(commands_, buffer.handle(), buffer.staging(), 1, &region);
}

void CommandSequence::startTimer(const std::string& label) {
  requireRecording("startTimer");
  if (queryPool_ == VK_NULL_HANDLE) return;
  if (timerOpen_) stopTimer();
  if (timerLabels_.size() >= timerCapacity_) throw std::logic_error("CommandSequence: more timers than its capacity");
  // Bottom of pipe: the timer starts once every earlier command has finished.
  vkCmdWriteTimestamp(commands_, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queryPool_, 2 * std::uint32_t(timerLabels_.size()));
  timerLabels_.push_back(label);
  timerOpen_ = true;
}

void CommandSequence::stopTimer() {
  requireRecording("stopTimer");
  if (queryPool_ == VK_NULL_HANDLE || !timerOpen_) return;
  vkCmdWriteTimestamp(commands_, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queryPool_,
                      2 * std::uint32_t(timerLabels_.size() - 1) + 1);
  timerOpen_ = false;
}

void CommandSequence::submitAndWait() {
  requireRecording("submitAndWait");
  if (timerOpen_) stopTimer();
  if (downloads_) {
    // The host reads downloaded data (mapped buffers or staging twins) after the fence.
    memoryBarrier(commands_, {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                              VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT});
  }
  recording_ = false;
  SDM_VK_CHECK(vkEndCommandBuffer(commands_));
  SDM_VK_CHECK(vkResetFences(device_.handle(), 1, &fence_));
  device_.submitAndWait(commands_, fence_);
  submitted_ = true;
}

void CommandSequence::read(const DeviceBuffer& buffer, void* out, VkDeviceSize bytes, VkDeviceSize offset) const {
  if (!submitted_) throw std::logic_error("CommandSequence::read before submitAndWait");
  if (bytes == 0) return;
  if (offset + bytes > buffer.bytes()) throw std::logic_error("read past the end of buffer '" + buffer.name() + "'");
  const std::byte* source = buffer.mapped() ? buffer.mapped() : const_cast<DeviceBuffer&>(buffer).stagingMapped();
  std::memcpy(out, source + offset, bytes);
}

std::vector<std::pair<std::string, double>> CommandSequence::timerMilliseconds() const {
  std::vector<std::pair<std::string, double>> result;
  if (queryPool_ == VK_NULL_HANDLE || timerLabels_.empty() || !submitted_) return result;
  std::vector<std::uint64_t> ticks(2 * timerLabels_.size());
  SDM_VK_CHECK(vkGetQueryPoolResults(device_.handle(), queryPool_, 0, std::uint32_t(ticks.size()),
                                     ticks.size() * sizeof(std::uint64_t), ticks.data(), sizeof(std::uint64_t),
                                     VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  const std::uint32_t bits = device_.info().timestampValidBits;
  const std::uint64_t mask = bits >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << bits) - 1;
  const double period = device_.info().timestampPeriod;  // nanoseconds per tick
  for (std::size_t t = 0; t < timerLabels_.size(); ++t) {
    const std::uint64_t elapsed = ((ticks[2 * t + 1] & mask) - (ticks[2 * t] & mask)) & mask;
    result.emplace_back(timerLabels_[t], double(elapsed) * period * 1e-6);
  }
  return result;
}

}  // namespace sdm::engine
