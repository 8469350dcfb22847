// The device copy of sdm::PointGrid (host/geometry/point_grid.h): the same cell size rule, the
// same layout (cells by (z * dimY + y) * dimX + x, CSR offsets cellStart, point indices
// cellPoints), built by the grid_* kernels from the positions on the device.
#ifndef SDM_POINT_GRID_GLSL
#define SDM_POINT_GRID_GLSL

struct GridLayout {
  float originX, originY, originZ;  // the bounding box's minimum corner
  float cellSize;
  int dimX, dimY, dimZ;
  uint cellCount;                   // dimX * dimY * dimZ
  // VkDispatchIndirectCommand for the kernels that run over the cellCount + 1 scan entries.
  uint scanGroupsX, scanGroupsY, scanGroupsZ;
  uint pointCount;
  uint requestedCells;  // the cells the CPU rule asked for; more than cellCount when capped by the buffers
};

vec3 gridOrigin(GridLayout g) { return vec3(g.originX, g.originY, g.originZ); }
ivec3 gridDimensions(GridLayout g) { return ivec3(g.dimX, g.dimY, g.dimZ); }

// PointGrid::cellIndex.
uint gridCellIndex(GridLayout g, int x, int y, int z) { return (uint(z) * uint(g.dimY) + uint(y)) * uint(g.dimX) + uint(x); }

// (p - origin) / cellSize, the continuous cell coordinate of PointGrid::cellOf.
precise vec3 gridCoordinate(GridLayout g, vec3 p) {
  precise vec3 c = (p - gridOrigin(g)) / g.cellSize;
  return c;
}

#endif
