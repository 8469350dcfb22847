#pragma once
// The push-constant blocks of the kernels in shaders/, as host structs named like the GLSL
// blocks. Each is static_asserted against the layout glslang reflected when it compiled the
// shader (shaders/<kernel>.spv.h): same size, same member offsets. Change one side and the
// build fails until the other follows.
#include <cstddef>
#include <cstdint>

#include "shaders/candidate_energy.spv.h"
#include "shaders/face_error.spv.h"
#include "shaders/grid_bounds.spv.h"
#include "shaders/grid_count.spv.h"
#include "shaders/grid_fill.spv.h"
#include "shaders/grid_layout.spv.h"
#include "shaders/neighbourhood_update.spv.h"
#include "shaders/scatter_positions.spv.h"
#include "shaders/winner_search.spv.h"

namespace sdm {

#define SDM_CHECK_BLOCK(kernel, Struct) \
  static_assert(sizeof(Struct) == shaders::kernel::layout::Struct::kSize, #Struct " differs in size from shaders/" #kernel ".comp")
#define SDM_CHECK_MEMBER(kernel, Struct, member)                                        \
  static_assert(offsetof(Struct, member) == shaders::kernel::layout::Struct::member, \
                #Struct "::" #member " has another offset in shaders/" #kernel ".comp")

struct WinnerSearchPush {
  std::uint32_t queryCount;
  float zeta;
  std::uint32_t resume;
  float slack;  // how far any vertex may have moved since the grid was built
};
SDM_CHECK_BLOCK(winner_search, WinnerSearchPush);
SDM_CHECK_MEMBER(winner_search, WinnerSearchPush, queryCount);
SDM_CHECK_MEMBER(winner_search, WinnerSearchPush, zeta);
SDM_CHECK_MEMBER(winner_search, WinnerSearchPush, resume);
SDM_CHECK_MEMBER(winner_search, WinnerSearchPush, slack);

struct NeighbourhoodUpdatePush {
  std::uint32_t touchedCount;
  float alpha;
  std::uint32_t entryOffset;
  std::uint32_t firstPass;
  std::uint32_t lastPass;
};
SDM_CHECK_BLOCK(neighbourhood_update, NeighbourhoodUpdatePush);
SDM_CHECK_MEMBER(neighbourhood_update, NeighbourhoodUpdatePush, touchedCount);
SDM_CHECK_MEMBER(neighbourhood_update, NeighbourhoodUpdatePush, alpha);
SDM_CHECK_MEMBER(neighbourhood_update, NeighbourhoodUpdatePush, entryOffset);
SDM_CHECK_MEMBER(neighbourhood_update, NeighbourhoodUpdatePush, firstPass);
SDM_CHECK_MEMBER(neighbourhood_update, NeighbourhoodUpdatePush, lastPass);

struct FaceErrorPush {
  std::uint32_t faceCount;
  std::uint32_t pointOffset;
  std::uint32_t firstPass;
};
SDM_CHECK_BLOCK(face_error, FaceErrorPush);
SDM_CHECK_MEMBER(face_error, FaceErrorPush, faceCount);
SDM_CHECK_MEMBER(face_error, FaceErrorPush, pointOffset);
SDM_CHECK_MEMBER(face_error, FaceErrorPush, firstPass);

struct CandidateEnergyPush {
  std::uint32_t candidateCount;
  std::uint32_t workOffset;
  std::uint32_t firstPass;
};
SDM_CHECK_BLOCK(candidate_energy, CandidateEnergyPush);
SDM_CHECK_MEMBER(candidate_energy, CandidateEnergyPush, candidateCount);
SDM_CHECK_MEMBER(candidate_energy, CandidateEnergyPush, workOffset);
SDM_CHECK_MEMBER(candidate_energy, CandidateEnergyPush, firstPass);

struct ScatterPositionsPush {
  std::uint32_t count;
  std::uint32_t masked;
};
SDM_CHECK_BLOCK(scatter_positions, ScatterPositionsPush);
SDM_CHECK_MEMBER(scatter_positions, ScatterPositionsPush, count);
SDM_CHECK_MEMBER(scatter_positions, ScatterPositionsPush, masked);

struct GridBoundsPush {
  std::uint32_t pointCount;
};
SDM_CHECK_BLOCK(grid_bounds, GridBoundsPush);
SDM_CHECK_MEMBER(grid_bounds, GridBoundsPush, pointCount);

struct GridLayoutPush {
  std::uint32_t pointCount;
  std::uint32_t partialCount;
  std::uint32_t maxCells;
  std::uint32_t cellCapacity;
  std::uint32_t scanBlock;
};
SDM_CHECK_BLOCK(grid_layout, GridLayoutPush);
SDM_CHECK_MEMBER(grid_layout, GridLayoutPush, pointCount);
SDM_CHECK_MEMBER(grid_layout, GridLayoutPush, partialCount);
SDM_CHECK_MEMBER(grid_layout, GridLayoutPush, maxCells);
SDM_CHECK_MEMBER(grid_layout, GridLayoutPush, cellCapacity);
SDM_CHECK_MEMBER(grid_layout, GridLayoutPush, scanBlock);

struct GridCountPush {
  std::uint32_t pointCount;
};
SDM_CHECK_BLOCK(grid_count, GridCountPush);
SDM_CHECK_MEMBER(grid_count, GridCountPush, pointCount);

struct GridFillPush {
  std::uint32_t pointCount;
};
SDM_CHECK_BLOCK(grid_fill, GridFillPush);
SDM_CHECK_MEMBER(grid_fill, GridFillPush, pointCount);

/// The GridLayout struct of shaders/include/point_grid.glsl, as the host reads it back.
struct GridLayoutData {
  float originX, originY, originZ;
  float cellSize;
  std::int32_t dimX, dimY, dimZ;
  std::uint32_t cellCount;
  std::uint32_t scanGroupsX, scanGroupsY, scanGroupsZ;
  std::uint32_t pointCount;
  std::uint32_t requestedCells;
};
static_assert(sizeof(GridLayoutData) == shaders::grid_layout::layout::GridLayoutBuffer::kSize,
              "GridLayoutData differs in size from GridLayout in shaders/include/point_grid.glsl");
static_assert(offsetof(GridLayoutData, cellSize) == shaders::grid_layout::layout::grid::cellSize);
static_assert(offsetof(GridLayoutData, dimX) == shaders::grid_layout::layout::grid::dimX);
static_assert(offsetof(GridLayoutData, cellCount) == shaders::grid_layout::layout::grid::cellCount);
static_assert(offsetof(GridLayoutData, scanGroupsX) == shaders::grid_layout::layout::grid::scanGroupsX);
static_assert(offsetof(GridLayoutData, pointCount) == shaders::grid_layout::layout::grid::pointCount);
static_assert(offsetof(GridLayoutData, requestedCells) == shaders::grid_layout::layout::grid::requestedCells);

#undef SDM_CHECK_BLOCK
#undef SDM_CHECK_MEMBER

}  // namespace sdm
