#version 450
// Grid rebuild, step 2 of 7, one workgroup: the bounding box from the partial boxes, then the
// layout exactly as the CPU computes it: winnerGridCellSize (host/fit/cpu_backend.cpp) and
// PointGrid::build (cell size floored at 1e-12 of the extent, enlarged by 1.25 while the grid
// has more than maxCells cells). Also writes the indirect dispatch size of the scan kernels.
// Where the buffers hold fewer cells than that (cellCapacity), the cells are enlarged further
// and requestedCells tells the host to grow the buffers: the grid is coarser, the winners the same.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "point_grid.glsl"

layout(push_constant, std430) uniform GridLayoutPush {
  uint pointCount;
  uint partialCount;
  uint maxCells;      // PointGrid::build's limit
  uint cellCapacity;  // cells the buffers hold (at most maxCells)
  uint scanBlock;  // entries per workgroup of grid_scan_blocks
} pc;

layout(std430, binding = 0) readonly buffer Partials { float partials[]; };
layout(std430, binding = 1) writeonly buffer GridLayoutBuffer { GridLayout grid; };

shared vec3 lowest[GROUP_SIZE];
shared vec3 highest[GROUP_SIZE];

// ivec3(floor(extent / size)) + 1, clamped so that the float-to-int conversion stays defined.
ivec3 dimensionsFor(vec3 extent, float size) {
  precise vec3 cells = floor(extent / size);
  return ivec3(min(cells, vec3(16777216.0))) + 1;
}

void main() {
  const uint local = gl_LocalInvocationID.x;
  vec3 lo = vec3(positiveInfinity()), hi = vec3(-positiveInfinity());
  for (uint k = local; k < pc.partialCount; k += GROUP_SIZE) {
    lo = min(lo, SDM_LOAD_VEC3(partials, 2u * k));
    hi = max(hi, SDM_LOAD_VEC3(partials, 2u * k + 1u));
  }
  lowest[local] = lo;
  highest[local] = hi;
  barrier();  // the writes above are visible to the first reduction step
  for (uint stride = GROUP_SIZE / 2u; stride > 0u; stride /= 2u) {
    if (local < stride) {
      lowest[local] = min(lowest[local], lowest[local + stride]);
      highest[local] = max(highest[local], highest[local + stride]);
    }
    barrier();  // this step's writes are visible to the next step's reads
  }
  if (local == 0u) {
    lo = lowest[0];
    hi = highest[0];
    // winnerGridCellSize: about 1.5 vertex spacings of a surface with this bounding box.
    precise vec3 e = max(hi - lo, vec3(1e-12));
    precise float boxArea = 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
    precise float cellRule = 1.5 * sqrt(boxArea / float(max(pc.pointCount, 1u)));
    // PointGrid::build.
    precise vec3 extent = hi - lo;
    precise float size = max(cellRule, 1e-12 * max(max(extent.x, extent.y), max(extent.z, 1e-30)));
    ivec3 dims = dimensionsFor(extent, size);
    // float products decide this exactly: below 2^24 they are exact, above it they exceed maxCells.
    for (uint k = 0u; k < 512u && float(dims.x) * float(dims.y) * float(dims.z) > float(pc.maxCells); ++k) {
      size *= 1.25;
      dims = dimensionsFor(extent, size);
    }
    const uint requested = uint(dims.x) * uint(dims.y) * uint(dims.z);
    for (uint k = 0u; k < 512u && float(dims.x) * float(dims.y) * float(dims.z) > float(pc.cellCapacity); ++k) {
      size *= 1.25;
      dims = dimensionsFor(extent, size);
    }
    const uint cells = uint(dims.x) * uint(dims.y) * uint(dims.z);
    grid.originX = lo.x;
    grid.originY = lo.y;
    grid.originZ = lo.z;
    grid.cellSize = size;
    grid.dimX = dims.x;
    grid.dimY = dims.y;
    grid.dimZ = dims.z;
    grid.cellCount = cells;
    grid.scanGroupsX = (cells + 1u + pc.scanBlock - 1u) / pc.scanBlock;
    grid.scanGroupsY = 1u;
    grid.scanGroupsZ = 1u;
    grid.pointCount = pc.pointCount;
    grid.requestedCells = requested;
  }
}
