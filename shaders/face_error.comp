#version 450
// (c) Eq. 3's per-face terms: for each face m, the sum over its corresponding points p (Omega_m)
// of H(p, f_m)^2, the squared distance to the face's plane, added in the CPU's order. A face
// with more than CHUNK points is summed over several passes (`pointOffset` = pass * CHUNK), the
// running sum kept in `sums` itself, which keeps each invocation's loop short.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "fit_kernels.glsl"

layout(constant_id = 1) const uint CHUNK = 8192;

layout(push_constant, std430) uniform FaceErrorPush {
  uint faceCount;
  uint pointOffset;  // pass * CHUNK
  uint firstPass;
} pc;

layout(std430, binding = 0) readonly buffer Positions { float positions[]; };
layout(std430, binding = 1) readonly buffer Triangles { uint triangles[]; };
layout(std430, binding = 2) readonly buffer PointStart { uint pointStart[]; };  // faceCount + 1
layout(std430, binding = 3) readonly buffer Points { float points[]; };
layout(std430, binding = 4) buffer Sums { float sums[]; };

void main() {
  const uint f = linearInvocationIndex();
  if (f < pc.faceCount) {
    const vec3 a = SDM_LOAD_VEC3(positions, triangles[3u * f]);
    const vec3 b = SDM_LOAD_VEC3(positions, triangles[3u * f + 1u]);
    const vec3 c = SDM_LOAD_VEC3(positions, triangles[3u * f + 2u]);
    precise float sum = pc.firstPass != 0u ? 0.0 : sums[f];
    const uint first = pointStart[f] + pc.pointOffset;
    const uint last = min(pointStart[f + 1u], first + CHUNK);
    for (uint p = first; p < last; ++p) {
      precise float h = planeDistance(SDM_LOAD_VEC3(points, p), a, b, c);
      sum += h * h;
    }
    sums[f] = sum;
  }
}
