#include "vulkan/kernel_set.h"

#include "compute_device.h"
#include "shaders/candidate_energy.spv.h"
#include "shaders/face_error.spv.h"
#include "shaders/grid_bounds.spv.h"
#include "shaders/grid_count.spv.h"
#include "shaders/grid_fill.spv.h"
#include "shaders/grid_layout.spv.h"
#include "shaders/grid_scan_add.spv.h"
#include "shaders/grid_scan_blocks.spv.h"
#include "shaders/grid_scan_sums.spv.h"
#include "shaders/neighbourhood_update.spv.h"
#include "shaders/scatter_positions.spv.h"
#include "shaders/winner_search.spv.h"
#include "vulkan/kernel_push_constants.h"

namespace sdm {
namespace {

KernelTuning resolved(const engine::ComputeDevice& device, KernelTuning t) {
  // lavapipe runs a workgroup on one thread, 8 lanes at a time: small groups spread a small
  // batch over all cores. GPUs want at least a warp.
  if (t.groupSize == 0) t.groupSize = device.info().type == VK_PHYSICAL_DEVICE_TYPE_CPU ? 8 : 64;
  return t;
}

engine::KernelSource source(const char* name, std::span<const std::uint32_t> spirv, std::uint32_t buffers,
                            std::uint32_t pushBytes, std::uint32_t groupSize,
                            std::vector<engine::SpecializationConstant> constants = {}) {
  return {name, spirv, buffers, pushBytes, groupSize, std::move(constants)};
}

}  // namespace

KernelSet::KernelSet(engine::ComputeDevice& device, const KernelTuning& requested)
    : tuning(resolved(device, requested)),
      winnerSearch(device, source("winner_search", shaders::winner_search::spirv, 7, sizeof(WinnerSearchPush),
                                  tuning.groupSize, {{1, tuning.winnerBudget}})),
      neighbourhoodUpdate(device, source("neighbourhood_update", shaders::neighbourhood_update::spirv, 10,
                                         sizeof(NeighbourhoodUpdatePush), tuning.groupSize, {{1, tuning.chunk}})),
      faceError(device, source("face_error", shaders::face_error::spirv, 5, sizeof(FaceErrorPush), tuning.groupSize,
                               {{1, tuning.chunk}})),
      candidateEnergy(device, source("candidate_energy", shaders::candidate_energy::spirv, 9, sizeof(CandidateEnergyPush),
                                     tuning.groupSize, {{1, tuning.chunk}})),
      scatterPositions(device, source("scatter_positions", shaders::scatter_positions::spirv, 4,
                                      sizeof(ScatterPositionsPush), tuning.groupSize)),
      gridBounds(device, source("grid_bounds", shaders::grid_bounds::spirv, 2, sizeof(GridBoundsPush), kReductionGroup,
                                {{1, kBoundsItems}})),
      gridLayout(device, source("grid_layout", shaders::grid_layout::spirv, 2, sizeof(GridLayoutPush), kReductionGroup)),
      gridCount(device, source("grid_count", shaders::grid_count::spirv, 5, sizeof(GridCountPush), tuning.groupSize)),
      gridScanBlocks(device, source("grid_scan_blocks", shaders::grid_scan_blocks::spirv, 4, 0, kReductionGroup,
                                    {{1, kScanItems}})),
      gridScanSums(device, source("grid_scan_sums", shaders::grid_scan_sums::spirv, 2, 0, kReductionGroup)),
      gridScanAdd(device, source("grid_scan_add", shaders::grid_scan_add::spirv, 3, 0, kReductionGroup, {{1, kScanItems}})),
      gridFill(device, source("grid_fill", shaders::grid_fill::spirv, 4, sizeof(GridFillPush), tuning.groupSize)) {}

}  // namespace sdm
