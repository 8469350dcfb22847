// The per-element arithmetic of host/fit/fit_kernels.h (and PointGrid::squaredDistance), written
// out operation by operation in the CPU's order. Everything is `precise` (SPIR-V NoContraction):
// no fused multiply-adds, no reassociation, so a device with IEEE float arithmetic (lavapipe)
// computes the CPU's bits, and any other stays within rounding of them.
#ifndef SDM_FIT_KERNELS_GLSL
#define SDM_FIT_KERNELS_GLSL

// glm::dot for vec3: tmp = a * b; tmp.x + tmp.y + tmp.z.
precise float glmDot(vec3 a, vec3 b) {
  precise float r = a.x * b.x + a.y * b.y + a.z * b.z;
  return r;
}

// glm::cross.
precise vec3 glmCross(vec3 x, vec3 y) {
  precise vec3 r = vec3(x.y * y.z - y.y * x.z, x.z * y.x - y.z * x.x, x.x * y.y - y.x * x.y);
  return r;
}

// PointGrid::squaredDistance: dx * dx + dy * dy + dz * dz.
precise float squaredDistance(vec3 a, vec3 b) {
  precise float dx = a.x - b.x;
  precise float dy = a.y - b.y;
  precise float dz = a.z - b.z;
  precise float r = dx * dx + dy * dy + dz * dz;
  return r;
}

// kernels::signedDistance: SD(v, p) = n_p . (v - p) (eq. 6).
precise float signedDistance(vec3 v, vec3 p, vec3 n) {
  precise vec3 d = v - p;
  precise float r = glmDot(n, d);
  return r;
}

// kernels::planeDistance: H(p, f), the distance from p to the plane of abc (to a if abc has no area).
precise float planeDistance(vec3 p, vec3 a, vec3 b, vec3 c) {
  precise vec3 n = glmCross(b - a, c - a);
  precise float len = sqrt(glmDot(n, n));
  precise vec3 pa = p - a;
  precise float r;
  if (!(len > 0.0)) {
    r = sqrt(glmDot(pa, pa));
  } else {
    r = abs(glmDot(pa, n)) / len;
  }
  return r;
}

#endif
