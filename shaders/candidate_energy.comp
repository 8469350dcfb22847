#version 450
// (c) Eq. 15 for each candidate position of a vertex i: E = sum over the faces m around i
// (Gamma_i, in MeshTopology::faces order) and their points p (Omega_m) of H(p, f_m)^2, with
// vertex i moved to the candidate, added in the CPU's order. The work of one candidate is the
// points of its faces one after another; a pass takes items [workOffset, workOffset + CHUNK) of
// that sequence and keeps the running sum in `energies`, which keeps each invocation's loops
// short (lavapipe cuts loops at 65,535 iterations).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "fit_kernels.glsl"

layout(constant_id = 1) const uint CHUNK = 8192;

layout(push_constant, std430) uniform CandidateEnergyPush {
  uint candidateCount;
  uint workOffset;  // pass * CHUNK
  uint firstPass;
} pc;

layout(std430, binding = 0) readonly buffer Positions { float positions[]; };
layout(std430, binding = 1) readonly buffer Triangles { uint triangles[]; };
layout(std430, binding = 2) readonly buffer VertexFaceStart { uint vertexFaceStart[]; };
layout(std430, binding = 3) readonly buffer VertexFaces { uint vertexFaces[]; };
layout(std430, binding = 4) readonly buffer PointStart { uint pointStart[]; };
layout(std430, binding = 5) readonly buffer Points { float points[]; };
layout(std430, binding = 6) readonly buffer CandidateVertex { uint candidateVertex[]; };
layout(std430, binding = 7) readonly buffer CandidatePositions { float candidatePositions[]; };
layout(std430, binding = 8) buffer Energies { float energies[]; };

void main() {
  const uint c = linearInvocationIndex();
  if (c < pc.candidateCount) {
    const uint v = candidateVertex[c];
    const vec3 candidate = SDM_LOAD_VEC3(candidatePositions, c);
    precise float energy = pc.firstPass != 0u ? 0.0 : energies[c];
    const uint passEnd = pc.workOffset + CHUNK;
    uint work = 0u;  // items of the faces before this one
    for (uint slot = vertexFaceStart[v]; slot < vertexFaceStart[v + 1u] && work < passEnd; ++slot) {
      const uint f = vertexFaces[slot];
      const uint count = pointStart[f + 1u] - pointStart[f];
      const uint first = max(work, pc.workOffset), last = min(work + count, passEnd);
      if (first < last) {
        const uvec3 t = uvec3(triangles[3u * f], triangles[3u * f + 1u], triangles[3u * f + 2u]);
        const vec3 a = t.x == v ? candidate : SDM_LOAD_VEC3(positions, t.x);
        const vec3 b = t.y == v ? candidate : SDM_LOAD_VEC3(positions, t.y);
        const vec3 d = t.z == v ? candidate : SDM_LOAD_VEC3(positions, t.z);
        const uint base = pointStart[f] - work;
        for (uint item = first; item < last; ++item) {
          precise float h = planeDistance(SDM_LOAD_VEC3(points, base + item), a, b, d);
          energy += h * h;
        }
      }
      work += count;
    }
    energies[c] = energy;
  }
}
