#version 450
// Grid rebuild, step 3 of 7: each point's cell (PointGrid::cellOf, clamped to the grid) and its
// slot among the points of that cell. cellCount is all zeros on entry (grid_scan_blocks restores
// that); the slots' order within a cell depends on scheduling, the winners do not (ties go to
// the smaller index whatever the visiting order).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "point_grid.glsl"

layout(push_constant, std430) uniform GridCountPush {
  uint pointCount;
} pc;

layout(std430, binding = 0) readonly buffer Positions { float positions[]; };
layout(std430, binding = 1) readonly buffer GridLayoutBuffer { GridLayout grid; };
layout(std430, binding = 2) buffer CellCount { uint cellCount[]; };
layout(std430, binding = 3) writeonly buffer PointCell { uint pointCell[]; };
layout(std430, binding = 4) writeonly buffer PointSlot { uint pointSlot[]; };

void main() {
  const uint i = linearInvocationIndex();
  if (i < pc.pointCount) {
    const vec3 p = SDM_LOAD_VEC3(positions, i);
    const ivec3 c = clamp(ivec3(floor(gridCoordinate(grid, p))), ivec3(0), gridDimensions(grid) - 1);
    const uint cell = gridCellIndex(grid, c.x, c.y, c.z);
    pointCell[i] = cell;
    pointSlot[i] = atomicAdd(cellCount[cell], 1u);
  }
}
