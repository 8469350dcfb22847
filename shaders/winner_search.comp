#version 450
// (a) findWinners: for each control point of a batch, the Euclidean-closest vertex v with
// SD(v, p) = n_p . (v - p) >= -zeta, ties to the smaller vertex index, as PointGrid::nearest finds
// it, on the same grid (the grid_* kernels build it from the same positions) with the same float
// arithmetic. Every query reads the same snapshot of positions.
//
// The visiting order differs from the CPU's, the winner does not: both compute the exact minimum
// of (squared distance, index) over the accepted vertices, and stop only when every cell not yet
// visited is farther than the best (the CPU's bound, (r - 1) * cellSize + wall for shell r).
// Instead of one shell of cells at a time, the kernel visits cubes of doubling Chebyshev radius
// (0, 1, 2, 4, ...) around the query's cell, each as the rows of cells along x between it and the
// previous cube: a row's cells are contiguous in cellPoints, so a row is one range of points,
// and a query far from the mesh costs O(R^2) steps instead of O(R^3).
//
// lavapipe silently stops a loop once an invocation has run 65,535 iterations, so the search is
// one flat loop of at most BUDGET steps (one step reads one point, or opens a row, or opens a
// cube). A query that needs more saves its state and reports UNFINISHED; the host then runs
// passes with `resume` set until none is left.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "fit_kernels.glsl"
#include "point_grid.glsl"

layout(constant_id = 1) const uint BUDGET = 16384;

layout(push_constant, std430) uniform WinnerSearchPush {
  uint queryCount;
  float zeta;   // accept SD >= -zeta; +infinity accepts every vertex (plain Kohonen)
  uint resume;  // 0: a fresh batch; 1: continue the queries left UNFINISHED
  // No vertex is farther than this from where it was when the grid was built: every lower
  // bound on a cell's distance is lowered by it, so a grid built a few batches ago still gives
  // the exact winner (the host rebuilds once the slack reaches a few cells).
  float slack;
} pc;

layout(std430, binding = 0) readonly buffer Positions { float positions[]; };
layout(std430, binding = 1) readonly buffer Queries { float queries[]; };  // point xyz, normal xyz
layout(std430, binding = 2) readonly buffer GridLayoutBuffer { GridLayout grid; };
layout(std430, binding = 3) readonly buffer CellStart { uint cellStart[]; };
layout(std430, binding = 4) readonly buffer CellPoints { uint cellPoints[]; };
layout(std430, binding = 5) buffer Winners { int winners[]; };
layout(std430, binding = 6) buffer SearchState { uint searchState[]; };  // STATE_WORDS per query

const int NO_WINNER = -1;
const int UNFINISHED = -2;
const uint STATE_WORDS = 8u;
const int NOT_OPENED = -2147483647;

void search(uint q) {
  const vec3 query = vec3(queries[6u * q], queries[6u * q + 1u], queries[6u * q + 2u]);
  const vec3 normal = vec3(queries[6u * q + 3u], queries[6u * q + 4u], queries[6u * q + 5u]);
  const float cellSize = grid.cellSize;
  const ivec3 dims = gridDimensions(grid);

  // PointGrid::nearest's set-up: the query's cell, the distance to that cell's walls (every cell
  // of shell r >= 1 is at least (r - 1) * cellSize + wall away), and the last shell in the grid.
  precise vec3 c = gridCoordinate(grid, query);
  const ivec3 centre = ivec3(floor(c));
  precise vec3 local = c - vec3(centre);
  precise float wallFraction = max(0.0, min(min(min(local.x, local.y), min(local.z, 1.0 - local.x)),
                                            min(1.0 - local.y, 1.0 - local.z)));
  precise float wall = cellSize * wallFraction;
  const ivec3 far = abs(dims - 1 - centre);
  const int lastShell = max(max(max(abs(centre.x), abs(centre.y)), max(abs(centre.z), far.x)), max(far.y, far.z));

  // The search state: the best point so far; the cube being visited, of Chebyshev radius
  // `outer` around the centre cell, minus the previous cube of radius inner(outer); the row of
  // cells (y, z) within it (z = NOT_OPENED before it starts); which end segment of a row that
  // crosses the previous cube; and the range of cellPoints still to read.
  float best = positiveInfinity();
  int bestIndex = NO_WINNER;
  int outer = 0, y = 0, z = NOT_OPENED;
  uint side = 0u, cursor = 0u, end = 0u;
  if (pc.resume != 0u) {
    const uint s = STATE_WORDS * q;
    best = uintBitsToFloat(searchState[s]);
    bestIndex = int(searchState[s + 1u]);
    outer = int(searchState[s + 2u]);
    y = int(searchState[s + 3u]);
    z = int(searchState[s + 4u]);
    side = searchState[s + 5u];
    cursor = searchState[s + 6u];
    end = searchState[s + 7u];
  }

  bool done = false;
  for (uint step = 0u; step < BUDGET; ++step) {
    if (cursor < end) {
      // One point: PointGrid::nearest's test, distance first, then the half-space.
      const uint index = cellPoints[cursor];
      cursor += 1u;
      const vec3 p = SDM_LOAD_VEC3(positions, index);
      precise float d = squaredDistance(p, query);
      const bool worse = d > best || (d == best && int(index) > bestIndex && bestIndex >= 0);
      if (!worse && signedDistance(p, query, normal) >= -pc.zeta) {
        best = d;
        bestIndex = int(index);
      }
      continue;
    }
    const int inner = outer == 0 ? -1 : outer / 2;  // radius of the cube already visited
    if (z == NOT_OPENED) {
      // Open the next cube, unless the visited one reaches past the grid or every cell outside
      // it (shells inner + 1 and up) is farther than the best.
      const int shell = inner + 1;
      if (shell > lastShell) {
        done = true;
        break;
      }
      if (shell > 0) {
        precise float bound = float(shell - 1) * cellSize + wall - pc.slack;
        if (bound > 0.0 && bound * bound > best) {
          done = true;
          break;
        }
      }
      z = max(centre.z - outer, 0);
      y = max(centre.y - outer, 0);
      side = 0u;
      continue;
    }
    // The next range: rows of cells along x over the cube's (y, z) square clipped to the grid.
    // A row outside the previous cube's square is entirely new; one inside it has two new end
    // segments, left and right of the previous cube.
    const int y0 = max(centre.y - outer, 0), y1 = min(centre.y + outer, dims.y - 1);
    if (z > min(centre.z + outer, dims.z - 1) || y0 > y1) {
      outer = outer == 0 ? 1 : 2 * outer;
      z = NOT_OPENED;
      continue;
    }
    // Rows that cannot hold a point as close as the best are skipped without reading them, a
    // whole plane of rows at once when its z alone is too far. (A lower bound, with a margin of
    // a hundredth of a cell for the rounding of cell coordinates: skipping never changes the
    // winner, it only saves reads.)
    precise float gapZ = max(max(max(float(z) - c.z, c.z - float(z + 1)) - 0.01, 0.0) * cellSize - pc.slack, 0.0);
    if (gapZ * gapZ > best) {
      z += 1;
      y = y0;
      side = 0u;
      continue;
    }
    const int rowY = y, rowZ = z;
    int x0, x1;
    bool rowDone = true;
    if (abs(z - centre.z) > inner || abs(y - centre.y) > inner) {
      x0 = centre.x - outer;
      x1 = centre.x + outer;
    } else if (side == 0u) {
      x0 = centre.x - outer;
      x1 = centre.x - inner - 1;
      side = 1u;
      rowDone = false;
    } else {
      x0 = centre.x + inner + 1;
      x1 = centre.x + outer;
      side = 0u;
    }
    if (rowDone) {
      y += 1;
      if (y > y1) {
        y = y0;
        z += 1;
      }
    }
    x0 = max(x0, 0);
    x1 = min(x1, dims.x - 1);
    precise float gapX = max(max(max(float(x0) - c.x, c.x - float(x1 + 1)) - 0.01, 0.0) * cellSize - pc.slack, 0.0);
    precise float gapY = max(max(max(float(rowY) - c.y, c.y - float(rowY + 1)) - 0.01, 0.0) * cellSize - pc.slack, 0.0);
    precise float gap2 = gapX * gapX + gapY * gapY + gapZ * gapZ;
    if (x0 <= x1 && !(gap2 > best)) {
      cursor = cellStart[gridCellIndex(grid, x0, rowY, rowZ)];
      end = cellStart[gridCellIndex(grid, x1, rowY, rowZ) + 1u];
    }
  }

  if (done) {
    winners[q] = bestIndex;
  } else {
    const uint s = STATE_WORDS * q;
    searchState[s] = floatBitsToUint(best);
    searchState[s + 1u] = uint(bestIndex);
    searchState[s + 2u] = uint(outer);
    searchState[s + 3u] = uint(y);
    searchState[s + 4u] = uint(z);
    searchState[s + 5u] = side;
    searchState[s + 6u] = cursor;
    searchState[s + 7u] = end;
    winners[q] = UNFINISHED;
  }
}

void main() {
  const uint q = linearInvocationIndex();
  // One invocation per query and no barrier in this kernel: invocations past the batch, and
  // queries an earlier pass finished, skip the work.
  if (q < pc.queryCount && (pc.resume == 0u || winners[q] == UNFINISHED)) {
    search(q);
  }
}
