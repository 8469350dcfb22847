#version 450
// Grid rebuild, step 6 of 7 (dispatched like grid_scan_blocks): adds each block's offset to its
// entries, which makes cellStart the exclusive prefix sum of the counts over the whole grid.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "point_grid.glsl"

layout(constant_id = 1) const uint ITEMS = 4;  // as in grid_scan_blocks

layout(std430, binding = 0) readonly buffer GridLayoutBuffer { GridLayout grid; };
layout(std430, binding = 1) buffer CellStart { uint cellStart[]; };
layout(std430, binding = 2) readonly buffer BlockSums { uint blockSums[]; };

void main() {
  const uint entries = grid.cellCount + 1u;
  const uint base = (gl_WorkGroupID.x * GROUP_SIZE + gl_LocalInvocationID.x) * ITEMS;
  const uint offset = blockSums[gl_WorkGroupID.x];
  for (uint k = 0u; k < ITEMS; ++k) {
    if (base + k < entries) cellStart[base + k] += offset;
  }
}
