#pragma once
// One command buffer, recorded and submitted again and again (Kompute's "Sequence"): uploads,
// dispatches, the barriers between them, downloads, and timestamp timers, then one submission
// waited with the device's timeout. A sequence is: begin(), uploads, then dispatches with
// barriers and downloads, then submitAndWait(), then read() and timerMilliseconds().
#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "device_buffer.h"

namespace sdm::engine {

class ComputeDevice;
class ComputeKernel;
class KernelBindings;

/// The hazard a barrier resolves; each names the earlier and the later access.
enum class Hazard {
  ComputeWriteComputeRead,   // a kernel reads or overwrites what an earlier kernel wrote (RAW, WAW)
  ComputeReadComputeWrite,   // a kernel overwrites what an earlier kernel read (WAR)
  ComputeWriteIndirectRead,  // an indirect dispatch takes its size from what a kernel wrote
  TransferWriteComputeRead,  // a kernel reads what a fill or copy wrote
  ComputeReadTransferWrite,  // a fill or copy overwrites what a kernel read or wrote
  TransferWriteVertexRead,   // a vertex shader reads what a staging copy wrote (the renderer's uploads)
};

class CommandSequence {
 public:
  explicit CommandSequence(ComputeDevice& device, std::uint32_t timerCapacity = 32);
  ~CommandSequence();
  CommandSequence(const CommandSequence&) = delete;
  CommandSequence& operator=(const CommandSequence&) = delete;

  /// Starts recording (after the previous submission has ended).
  void begin();

  /// Copies host data into the buffer. Uploads come before the first dispatch of a sequence: with
  /// host-visible buffers they are plain memory copies, made at once.
  void upload(DeviceBuffer& buffer, const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
  template <typename T>
  void upload(TypedBuffer<T>& buffer, std::span<const T> data) {
    upload(buffer.buffer(), data.data(), TypedBuffer<T>::bytes(data.size()));
  }
  /// vkCmdFillBuffer: `bytes` (a multiple of 4) of the 32-bit word `value`.
  void fill(DeviceBuffer& buffer, std::uint32_t value, VkDeviceSize bytes, VkDeviceSize offset = 0);

  /// A dispatch of enough workgroups for `invocations` (split across y past the device's limit).
  void dispatch(const KernelBindings& bindings, const void* push, std::uint32_t pushBytes, std::uint32_t invocations);
  template <typename Push>
  void dispatch(const KernelBindings& bindings, const Push& push, std::uint32_t invocations) {
    dispatch(bindings, &push, sizeof(Push), invocations);
  }
  /// A dispatch of `groups` workgroups along x.
  void dispatchGroups(const KernelBindings& bindings, const void* push, std::uint32_t pushBytes, std::uint32_t groups);
  template <typename Push>
  void dispatchGroups(const KernelBindings& bindings, const Push& push, std::uint32_t groups) {
    dispatchGroups(bindings, &push, sizeof(Push), groups);
  }
  /// A dispatch whose VkDispatchIndirectCommand lies in `arguments` at `offset`.
  void dispatchIndirect(const KernelBindings& bindings, const void* push, std::uint32_t pushBytes,
                        const DeviceBuffer& arguments, VkDeviceSize offset);

  void barrier(Hazard hazard);

  /// The command buffer being recorded, for the commands other engine classes record into the
  /// same submission (render passes and draws: OffscreenTarget, GraphicsPipeline).
  VkCommandBuffer recordingBuffer() const;

  /// Makes `bytes` of the buffer readable by read() after the submission (records the copy to
  /// the staging twin, or nothing but the final host barrier with host-visible buffers).
  void download(DeviceBuffer& buffer, VkDeviceSize bytes, VkDeviceSize offset = 0);

  /// Timestamps around the commands recorded between start and stop, labelled; a no-op where the
  /// queue has no timestamps (timersSupported()).
  void startTimer(const std::string& label);
  void stopTimer();
  bool timersSupported() const { return queryPool_ != VK_NULL_HANDLE; }

  /// Ends recording, submits, and waits (ComputeDevice::submitAndWait: timeout, device loss).
  void submitAndWait();

  /// After submitAndWait: downloaded bytes, and each timer's device time in milliseconds.
  void read(const DeviceBuffer& buffer, void* out, VkDeviceSize bytes, VkDeviceSize offset = 0) const;
  template <typename T>
  void read(const TypedBuffer<T>& buffer, std::span<T> out) const {
    read(buffer.buffer(), out.data(), TypedBuffer<T>::bytes(out.size()));
  }
  std::vector<std::pair<std::string, double>> timerMilliseconds() const;

 private:
  void requireRecording(const char* what) const;
  void bindForDispatch(const KernelBindings& bindings, const void* push, std::uint32_t pushBytes);

  ComputeDevice& device_;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkQueryPool queryPool_ = VK_NULL_HANDLE;
  std::uint32_t timerCapacity_;
  std::vector<std::string> timerLabels_;
  bool timerOpen_ = false;
  bool recording_ = false, dispatched_ = false, downloads_ = false, submitted_ = false;
};

}  // namespace sdm::engine
