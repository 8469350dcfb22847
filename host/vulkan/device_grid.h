#pragma once
// The winner grid on the device: the same layout as the CPU backend's PointGrid (cell size
// winnerGridCellSize, cells enlarged past 2^22), rebuilt from the positions buffer by seven small
// kernels - bounds, layout, count, three scan steps, fill - without a round trip to the host.
#include <cstdint>

#include "command_sequence.h"
#include "compute_kernel.h"
#include "device_buffer.h"
#include "vulkan/kernel_push_constants.h"
#include "vulkan/kernel_set.h"

namespace sdm {

class DeviceGrid {
 public:
  static constexpr std::uint32_t kMaxCells = 1u << 22;  // PointGrid::build's default

  DeviceGrid(engine::ComputeDevice& device, const KernelSet& kernels);

  /// Sizes the buffers for `pointCount` points; the cell buffers start at an estimate for a
  /// closed surface and grow when a rebuild asks for more (see grow()).
  void reserve(std::uint32_t pointCount);
  /// Records what must precede the sequence's first dispatch: zeroing newly allocated counters.
  void recordPreparation(engine::CommandSequence& sequence);
  /// Records the rebuild from `positions`; the caller adds the barrier before the grid's readers.
  void recordRebuild(engine::CommandSequence& sequence, const engine::DeviceBuffer& positions);
  /// Records the download of the layout (read it with layout() after the submission).
  void recordLayoutDownload(engine::CommandSequence& sequence);
  /// After the submission: the layout the rebuild made. If it had to use coarser cells than the
  /// CPU rule because the buffers were too small, notes the size they should have.
  GridLayoutData readLayout(const engine::CommandSequence& sequence);
  /// Before recording: grows the cell buffers as readLayout noted. Returns true when it did (the
  /// grid is then gone and must be rebuilt).
  bool applyGrowth();

  const engine::DeviceBuffer& layoutBuffer() const { return layout_.buffer(); }
  const engine::DeviceBuffer& cellStart() const { return cellStart_.buffer(); }
  const engine::DeviceBuffer& cellPoints() const { return cellPoints_.buffer(); }
  std::uint32_t cellCapacity() const { return cellCapacity_; }

 private:
  void reserveCells(std::uint32_t cells);

  engine::ComputeDevice& device_;
  const KernelSet& kernels_;
  std::uint32_t pointCount_ = 0, cellCapacity_ = 0, wantedCells_ = 0;
  bool countsNeedZero_ = false;
  engine::TypedBuffer<GridLayoutData> layout_;
  engine::TypedBuffer<float> partials_;
  engine::TypedBuffer<std::uint32_t> cellCount_, cellStart_, blockSums_, pointCell_, pointSlot_, cellPoints_;
  engine::KernelBindings bounds_, layoutBindings_, count_, scanBlocks_, scanSums_, scanAdd_, fill_;
};

}  // namespace sdm
