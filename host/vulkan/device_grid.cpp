#include "vulkan/device_grid.h"

#include <algorithm>
#include <cmath>

namespace sdm {
namespace {

std::uint32_t groupsFor(std::uint32_t items, std::uint32_t perGroup) { return items / perGroup + (items % perGroup != 0); }

// Cells the CPU rule gives a closed surface of n points in a cube-like box: (n / 13.5)^1.5 for
// the volume, plus the faces, edges and corner of the rounded-up grid.
std::uint32_t estimatedCells(std::uint32_t n) {
  const double a = std::sqrt(double(n) / 13.5);
  return std::uint32_t(std::min<double>(DeviceGrid::kMaxCells, a * a * a + 3.0 * a * a + 3.0 * a + 64.0));
}

}  // namespace

DeviceGrid::DeviceGrid(engine::ComputeDevice& device, const KernelSet& kernels)
    : device_(device), kernels_(kernels),
      layout_(device, "grid layout", engine::BufferUsage::StorageAndIndirect),
      partials_(device, "grid partial bounds"),
      cellCount_(device, "grid cell counts"),
      cellStart_(device, "grid cell starts"),
      blockSums_(device, "grid scan block sums"),
      pointCell_(device, "grid point cells"),
      pointSlot_(device, "grid point slots"),
      cellPoints_(device, "grid cell points"),
      bounds_(device, kernels.gridBounds),
      layoutBindings_(device, kernels.gridLayout),
      count_(device, kernels.gridCount),
      scanBlocks_(device, kernels.gridScanBlocks),
      scanSums_(device, kernels.gridScanSums),
      scanAdd_(device, kernels.gridScanAdd),
      fill_(device, kernels.gridFill) {
  layout_.reserve(1);
}

void DeviceGrid::reserve(std::uint32_t pointCount) {
  pointCount_ = pointCount;
  partials_.reserve(6 * std::size_t(groupsFor(pointCount, KernelSet::kReductionGroup * KernelSet::kBoundsItems)));
  pointCell_.reserve(pointCount);
  pointSlot_.reserve(pointCount);
  cellPoints_.reserve(pointCount);
  reserveCells(std::max(cellCapacity_, estimatedCells(pointCount)));
}

void DeviceGrid::reserveCells(std::uint32_t cells) {
  cellCapacity_ = std::min(cells, kMaxCells);
  if (cellCount_.reserve(std::size_t(cellCapacity_) + 1)) countsNeedZero_ = true;
  cellStart_.reserve(std::size_t(cellCapacity_) + 1);
  blockSums_.reserve(groupsFor(cellCapacity_ + 1, KernelSet::kScanBlock));
}

void DeviceGrid::recordPreparation(engine::CommandSequence& sequence) {
  if (!countsNeedZero_) return;
  // grid_count adds to counters that grid_scan_blocks leaves at zero: start them at zero.
  sequence.fill(cellCount_.buffer(), 0u, cellCount_.buffer().bytes());
  countsNeedZero_ = false;
}

void DeviceGrid::recordRebuild(engine::CommandSequence& sequence, const engine::DeviceBuffer& positions) {
  using engine::Hazard;
  const std::uint32_t partialCount = groupsFor(pointCount_, KernelSet::kReductionGroup * KernelSet::kBoundsItems);
  bounds_.bind({&positions, &partials_.buffer()});
  layoutBindings_.bind({&partials_.buffer(), &layout_.buffer()});
  count_.bind({&positions, &layout_.buffer(), &cellCount_.buffer(), &pointCell_.buffer(), &pointSlot_.buffer()});
  scanBlocks_.bind({&layout_.buffer(), &cellCount_.buffer(), &cellStart_.buffer(), &blockSums_.buffer()});
  scanSums_.bind({&layout_.buffer(), &blockSums_.buffer()});
  scanAdd_.bind({&layout_.buffer(), &cellStart_.buffer(), &blockSums_.buffer()});
  fill_.bind({&pointCell_.buffer(), &pointSlot_.buffer(), &cellStart_.buffer(), &cellPoints_.buffer()});

  sequence.dispatchGroups(bounds_, GridBoundsPush{pointCount_}, partialCount);
  sequence.barrier(Hazard::ComputeWriteComputeRead);  // grid_layout reads the partial boxes
  sequence.dispatchGroups(layoutBindings_,
                          GridLayoutPush{pointCount_, partialCount, kMaxCells, cellCapacity_, KernelSet::kScanBlock}, 1);
  sequence.barrier(Hazard::ComputeWriteIndirectRead);  // the scans' group counts and grid_count read the layout
  sequence.dispatch(count_, GridCountPush{pointCount_}, pointCount_);
  sequence.barrier(Hazard::ComputeWriteComputeRead);  // grid_scan_blocks reads (and zeroes) the counts
  sequence.dispatchIndirect(scanBlocks_, nullptr, 0, layout_.buffer(), offsetof(GridLayoutData, scanGroupsX));
  sequence.barrier(Hazard::ComputeWriteComputeRead);  // grid_scan_sums reads the block totals
  sequence.dispatchGroups(scanSums_, nullptr, 0, 1);
  sequence.barrier(Hazard::ComputeWriteComputeRead);  // grid_scan_add reads the block offsets
  sequence.dispatchIndirect(scanAdd_, nullptr, 0, layout_.buffer(), offsetof(GridLayoutData, scanGroupsX));
  sequence.barrier(Hazard::ComputeWriteComputeRead);  // grid_fill reads the finished cell starts
  sequence.dispatch(fill_, GridFillPush{pointCount_}, pointCount_);
}

void DeviceGrid::recordLayoutDownload(engine::CommandSequence& sequence) {
  sequence.download(layout_.buffer(), sizeof(GridLayoutData));
}

GridLayoutData DeviceGrid::readLayout(const engine::CommandSequence& sequence) {
  GridLayoutData layout{};
  sequence.read(layout_.buffer(), &layout, sizeof layout);
  if (layout.requestedCells > cellCapacity_ && cellCapacity_ < kMaxCells) wantedCells_ = layout.requestedCells;
  return layout;
}

bool DeviceGrid::applyGrowth() {
  if (wantedCells_ <= cellCapacity_) return false;
  reserveCells(wantedCells_);
  wantedCells_ = 0;
  return true;
}

}  // namespace sdm
