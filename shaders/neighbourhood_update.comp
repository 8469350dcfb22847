#version 450
// (b) The moves of eq. 17 for one batch, in gather form (NeighbourhoodBatch in
// host/fit/fit_backend.h; kernels::neighbourhoodMove is the CPU twin): one invocation per touched
// vertex sums over the selections that reach it, in ascending selection order, reading only the
// batch's snapshot of positions. No atomics, so the result is deterministic. The new positions go
// to `moved`; scatter_positions then writes the free ones back (a separate dispatch, so that no
// invocation overwrites a position another one still reads).
//
// A vertex reached by more than CHUNK selections is summed over several passes (`entryOffset`
// = pass * CHUNK), the running sums kept in `accumulators`, which leaves the float additions in
// the CPU's order and keeps every invocation's loop short (lavapipe cuts loops at 65,535).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(constant_id = 1) const uint CHUNK = 8192;

layout(push_constant, std430) uniform NeighbourhoodUpdatePush {
  uint touchedCount;
  float alpha;
  uint entryOffset;  // pass * CHUNK
  uint firstPass;
  uint lastPass;
} pc;

layout(std430, binding = 0) readonly buffer Positions { float positions[]; };
layout(std430, binding = 1) readonly buffer Targets { float targets[]; };       // p_k
layout(std430, binding = 2) readonly buffer SelectionWinners { uint selectionWinners[]; };  // c_k
layout(std430, binding = 3) readonly buffer Touched { uint touched[]; };
layout(std430, binding = 4) readonly buffer EntryStart { uint entryStart[]; };
layout(std430, binding = 5) readonly buffer Selection { uint selection[]; };
layout(std430, binding = 6) readonly buffer Weight { float weight[]; };
layout(std430, binding = 7) readonly buffer Anchored { uint anchored[]; };
layout(std430, binding = 8) buffer Accumulators { float accumulators[]; };  // pull xyz, total, keep xyz, unused
layout(std430, binding = 9) writeonly buffer Moved { float moved[]; };

void main() {
  const uint i = linearInvocationIndex();
  if (i < pc.touchedCount) {
    const vec3 position = SDM_LOAD_VEC3(positions, touched[i]);
    precise vec3 pull = vec3(0.0), keep = vec3(0.0);
    precise float total = 0.0;
    if (pc.firstPass == 0u) {
      pull = vec3(accumulators[8u * i], accumulators[8u * i + 1u], accumulators[8u * i + 2u]);
      total = accumulators[8u * i + 3u];
      keep = vec3(accumulators[8u * i + 4u], accumulators[8u * i + 5u], accumulators[8u * i + 6u]);
    }
    const uint first = entryStart[i] + pc.entryOffset;
    const uint last = min(entryStart[i + 1u], first + CHUNK);
    for (uint e = first; e < last; ++e) {
      const uint k = selection[e];
      const float g = weight[e];
      pull += g * (SDM_LOAD_VEC3(targets, k) - position);
      keep += g * (position - SDM_LOAD_VEC3(positions, selectionWinners[k]));
      total += g;
    }
    if (pc.lastPass != 0u) {
      precise float scale = 1.0 / max(1.0, total);
      precise vec3 result;
      if (anchored[i] != 0u) {
        result = position + pull * scale;  // the proposal; the host applies Psi
      } else {
        result = position + (pull + pc.alpha * keep) * scale;
      }
      SDM_STORE_VEC3(moved, i, result);
    } else {
      accumulators[8u * i] = pull.x;
      accumulators[8u * i + 1u] = pull.y;
      accumulators[8u * i + 2u] = pull.z;
      accumulators[8u * i + 3u] = total;
      accumulators[8u * i + 4u] = keep.x;
      accumulators[8u * i + 5u] = keep.y;
      accumulators[8u * i + 6u] = keep.z;
    }
  }
}
