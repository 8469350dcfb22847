#version 450
// positions[indices[i]] = values[i]: the host's changed positions (setPositions for some
// vertices, uploaded as pairs), or the free vertices' moves after neighbourhood_update (with
// `masked`, entries whose mask is nonzero - the anchored vertices - are left to the host).
// Indices are distinct, so the writes never collide.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(push_constant, std430) uniform ScatterPositionsPush {
  uint count;
  uint masked;
} pc;

layout(std430, binding = 0) readonly buffer Indices { uint indices[]; };
layout(std430, binding = 1) readonly buffer Values { float values[]; };
layout(std430, binding = 2) readonly buffer Mask { uint mask[]; };
layout(std430, binding = 3) buffer Positions { float positions[]; };

void main() {
  const uint i = linearInvocationIndex();
  if (i < pc.count && (pc.masked == 0u || mask[i] == 0u)) {
    const vec3 v = SDM_LOAD_VEC3(values, i);
    SDM_STORE_VEC3(positions, indices[i], v);
  }
}
