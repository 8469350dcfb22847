// Declarations every kernel shares: the workgroup size, the 1D invocation index and packed
// vec3 arrays.
#ifndef SDM_COMMON_GLSL
#define SDM_COMMON_GLSL

// The workgroup size is specialization constant 0 (ComputeKernel's convention), a power of two
// where a kernel reduces in shared memory. Kernels use GROUP_SIZE, never gl_WorkGroupSize: with
// local_size_x_id and no local_size_x, gl_WorkGroupSize.x read 1 on lavapipe (Mesa 22.3, measured).
layout(constant_id = 0) const uint GROUP_SIZE = 64;
layout(local_size_x_id = 0) in;

// A 1D problem dispatched as a 2D grid of workgroups: the host splits the group count across y
// when it exceeds the device's maxComputeWorkGroupCount[0].
uint linearInvocationIndex() {
  return (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * GROUP_SIZE + gl_LocalInvocationID.x;
}

uint linearWorkGroupIndex() { return gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x; }

float positiveInfinity() { return uintBitsToFloat(0x7f800000u); }

// vec3 arrays are stored as tightly packed floats (std430 would pad vec3 to 16 bytes), so the
// host copies glm::vec3 spans byte for byte.
#define SDM_LOAD_VEC3(array, i) vec3(array[3u * (i)], array[3u * (i) + 1u], array[3u * (i) + 2u])
#define SDM_STORE_VEC3(array, i, v) \
  array[3u * (i)] = (v).x;          \
  array[3u * (i) + 1u] = (v).y;     \
  array[3u * (i) + 2u] = (v).z

#endif
