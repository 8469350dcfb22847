#version 450
// Grid rebuild, step 4 of 7 (dispatched indirectly, one workgroup per BLOCK entries): the
// exclusive prefix sum of cellCount within each block, into cellStart, and each block's total.
// Reading a count also resets it to zero, which grid_count relies on in the next rebuild.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "point_grid.glsl"

layout(constant_id = 1) const uint ITEMS = 4;         // entries per invocation

layout(std430, binding = 0) readonly buffer GridLayoutBuffer { GridLayout grid; };
layout(std430, binding = 1) buffer CellCount { uint cellCount[]; };
layout(std430, binding = 2) writeonly buffer CellStart { uint cellStart[]; };
layout(std430, binding = 3) writeonly buffer BlockSums { uint blockSums[]; };

shared uint partial[GROUP_SIZE];

void main() {
  const uint local = gl_LocalInvocationID.x;
  const uint entries = grid.cellCount + 1u;  // the last entry's count is always zero
  const uint base = (gl_WorkGroupID.x * GROUP_SIZE + local) * ITEMS;
  uint sum = 0u;
  for (uint k = 0u; k < ITEMS; ++k) {
    if (base + k < entries) sum += cellCount[base + k];
  }
  // Hillis-Steele inclusive scan of the invocations' sums.
  partial[local] = sum;
  barrier();  // every sum is visible before the first step reads its neighbour's
  for (uint offset = 1u; offset < GROUP_SIZE; offset *= 2u) {
    const uint left = local >= offset ? partial[local - offset] : 0u;
    barrier();  // every read of this step happens before any write of it
    partial[local] += left;
    barrier();  // this step's writes are visible to the next step's reads
  }
  uint running = partial[local] - sum;
  for (uint k = 0u; k < ITEMS; ++k) {
    if (base + k < entries) {
      const uint count = cellCount[base + k];
      cellStart[base + k] = running;
      running += count;
      cellCount[base + k] = 0u;
    }
  }
  if (local == GROUP_SIZE - 1u) blockSums[gl_WorkGroupID.x] = partial[local];
}
