#version 450
// Grid rebuild, step 5 of 7, one workgroup: the exclusive prefix sum of the block totals, in
// place (at most maxCells / BLOCK + 1 of them: each invocation takes a contiguous run).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "point_grid.glsl"

layout(std430, binding = 0) readonly buffer GridLayoutBuffer { GridLayout grid; };
layout(std430, binding = 1) buffer BlockSums { uint blockSums[]; };

shared uint partial[GROUP_SIZE];

void main() {
  const uint local = gl_LocalInvocationID.x;
  const uint blocks = grid.scanGroupsX;
  const uint run = (blocks + GROUP_SIZE - 1u) / GROUP_SIZE;
  const uint first = min(local * run, blocks), last = min(first + run, blocks);
  uint sum = 0u;
  for (uint b = first; b < last; ++b) sum += blockSums[b];
  partial[local] = sum;
  barrier();  // every sum is visible before the first step reads its neighbour's
  for (uint offset = 1u; offset < GROUP_SIZE; offset *= 2u) {
    const uint left = local >= offset ? partial[local - offset] : 0u;
    barrier();  // every read of this step happens before any write of it
    partial[local] += left;
    barrier();  // this step's writes are visible to the next step's reads
  }
  uint running = partial[local] - sum;
  for (uint b = first; b < last; ++b) {
    const uint total = blockSums[b];
    blockSums[b] = running;
    running += total;
  }
}
