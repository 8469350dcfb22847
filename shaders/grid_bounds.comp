#version 450
// Grid rebuild, step 1 of 7: the bounding box of the positions, one partial box per workgroup
// (a shared-memory reduction; min and max are exact, so the order does not matter).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(constant_id = 1) const uint ITEMS = 4;         // points per invocation

layout(push_constant, std430) uniform GridBoundsPush {
  uint pointCount;
} pc;

layout(std430, binding = 0) readonly buffer Positions { float positions[]; };
layout(std430, binding = 1) writeonly buffer Partials { float partials[]; };  // min xyz, max xyz per group

shared vec3 lowest[GROUP_SIZE];
shared vec3 highest[GROUP_SIZE];

void main() {
  const uint group = linearWorkGroupIndex();
  const uint local = gl_LocalInvocationID.x;
  vec3 lo = vec3(positiveInfinity()), hi = vec3(-positiveInfinity());
  for (uint k = 0u; k < ITEMS; ++k) {
    const uint i = (group * ITEMS + k) * GROUP_SIZE + local;
    if (i < pc.pointCount) {
      const vec3 p = SDM_LOAD_VEC3(positions, i);
      lo = min(lo, p);
      hi = max(hi, p);
    }
  }
  lowest[local] = lo;
  highest[local] = hi;
  // Every invocation reaches every barrier: the loop bounds below are the same for the group.
  barrier();  // the writes above are visible to the first reduction step
  for (uint stride = GROUP_SIZE / 2u; stride > 0u; stride /= 2u) {
    if (local < stride) {
      lowest[local] = min(lowest[local], lowest[local + stride]);
      highest[local] = max(highest[local], highest[local + stride]);
    }
    barrier();  // this step's writes are visible to the next step's reads
  }
  if (local == 0u) {
    SDM_STORE_VEC3(partials, 2u * group, lowest[0]);
    SDM_STORE_VEC3(partials, 2u * group + 1u, highest[0]);
  }
}
