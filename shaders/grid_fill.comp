#version 450
// Grid rebuild, step 7 of 7: every point into its slot of its cell, cellPoints[cellStart[cell] + slot].
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(push_constant, std430) uniform GridFillPush {
  uint pointCount;
} pc;

layout(std430, binding = 0) readonly buffer PointCell { uint pointCell[]; };
layout(std430, binding = 1) readonly buffer PointSlot { uint pointSlot[]; };
layout(std430, binding = 2) readonly buffer CellStart { uint cellStart[]; };
layout(std430, binding = 3) writeonly buffer CellPoints { uint cellPoints[]; };

void main() {
  const uint i = linearInvocationIndex();
  if (i < pc.pointCount) cellPoints[cellStart[pointCell[i]] + pointSlot[i]] = i;
}
