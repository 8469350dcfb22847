#pragma once
// Every compute pipeline of the fit, built once per backend (style habit 3: build once, query
// many) from the SPIR-V the build embedded, with their sizes as specialization constants.
#include <cstdint>

#include "compute_kernel.h"

namespace sdm {

/// Sizes that shape the kernels; the defaults suit lavapipe and GPUs alike.
struct KernelTuning {
  /// Loop steps one winner-search invocation runs per pass before it saves its state (lavapipe
  /// silently stops loops at 65,535 iterations; a quarter of that leaves a wide margin).
  std::uint32_t winnerBudget = 16384;
  /// Entries (selections, points) one invocation of the update, error and energy kernels adds
  /// per pass; longer lists take several passes.
  std::uint32_t chunk = 8192;
  /// Workgroup size of the per-element kernels; 0 picks by device (8 on a CPU, 64 on a GPU).
  std::uint32_t groupSize = 0;
};

class KernelSet {
 public:
  KernelSet(engine::ComputeDevice& device, const KernelTuning& tuning);

  static constexpr std::uint32_t kReductionGroup = 256;  // grid_bounds, grid_layout, scans
  static constexpr std::uint32_t kScanItems = 4;         // entries per scan invocation
  static constexpr std::uint32_t kScanBlock = kReductionGroup * kScanItems;
  static constexpr std::uint32_t kBoundsItems = 4;       // points per grid_bounds invocation

  const KernelTuning tuning;
  engine::ComputeKernel winnerSearch, neighbourhoodUpdate, faceError, candidateEnergy, scatterPositions;
  engine::ComputeKernel gridBounds, gridLayout, gridCount, gridScanBlocks, gridScanSums, gridScanAdd, gridFill;
};

}  // namespace sdm
