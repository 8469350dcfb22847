#version 450
// One corner of one face of the mesh (or of the ghost) in one view: three invocations per face,
// gl_VertexIndex = 3 * face + corner, pulling the face's corners from storage buffers so that
// each corner also knows its face's normal. The arithmetic is rasterizer.cpp's, in its order
// (glmDot, glmCross: no fused multiply-adds), so shades match the software renderer's.
#extension GL_GOOGLE_include_directive : require
#include "fit_kernels.glsl"
#include "render_view.glsl"

layout(std430, set = 0, binding = 0) readonly buffer Positions { float positions[]; };  // xyz per vertex
layout(std430, set = 0, binding = 1) readonly buffer Triangles { uint triangles[]; };  // 3 per face
layout(std430, set = 0, binding = 2) readonly buffer Colours { float colours[]; };     // rgb per vertex
layout(std430, set = 0, binding = 3) readonly buffer RedFaces { uint redFaces[]; };    // 4 face bytes per word

const float BACK_FACE_DEPTH_BIAS = 1.0 / 524288.0;  // 2^-19 of the [0, 1] depth range
const float MAX_DEPTH = 1.0 - 1.0 / 65536.0;          // a biased face stays inside the depth range

layout(location = 0) noperspective out vec3 vertexColour;
layout(location = 1) flat out float brightness;  // the Lambert factor applied to the colour
layout(location = 2) flat out uint red;          // 1: draw the face red
layout(location = 3) noperspective out float unbiasedDepth;  // the depth without the bias below

vec3 loadPosition(uint v) { return vec3(positions[3u * v], positions[3u * v + 1u], positions[3u * v + 2u]); }

// Where a world point lands: normalized device x, y (pixel rows run down: NDC y = -1 is the
// top row, so "up" is negative y) and depth.
vec3 ndc(vec3 p) {
  precise vec3 d = p - view.centre;
  precise vec3 r = vec3(glmDot(d, view.right) * view.ndcPerUnit, -glmDot(d, view.up) * view.ndcPerUnit,
                        0.5 + glmDot(d, view.forward) * view.depthPerUnit);
  return r;
}

bool finite(vec3 p) { return !any(isnan(p)) && !any(isinf(p)); }

void main() {
  const uint face = uint(gl_VertexIndex) / 3u, corner = uint(gl_VertexIndex) % 3u;
  const uvec3 t = uvec3(triangles[3u * face], triangles[3u * face + 1u], triangles[3u * face + 2u]);
  const vec3 a = loadPosition(t.x), b = loadPosition(t.y), c = loadPosition(t.z);
  const uint index = corner == 0u ? t.x : (corner == 1u ? t.y : t.z);

  precise vec3 n = glmCross(b - a, c - a);
  precise float len = sqrt(glmDot(n, n));
  precise float lambert = len > 0.0 ? abs(glmDot(n / len, view.light)) : 1.0;
  precise float lit = 1.0 - view.shading + view.shading * lambert;
  brightness = lit;
  const bool back = glmDot(n, view.forward) > 0.0;
  bool flagged = false;
  if ((view.flags & RENDER_RED_FACES) != 0u) flagged = ((redFaces[face >> 2u] >> (8u * (face & 3u))) & 0xffu) != 0u;
  red = (flagged || (back && (view.flags & RENDER_BACK_FACES_RED) != 0u)) ? 1u : 0u;
  vertexColour = (view.flags & RENDER_VERTEX_COLOURS) != 0u
                     ? vec3(colours[3u * index], colours[3u * index + 1u], colours[3u * index + 2u])
                     : view.grey;

  // The software renderer skips a face with a non-finite corner: all three corners of such a
  // face go to the same point outside the view, and the face is clipped away.
  if (!finite(a) || !finite(b) || !finite(c)) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    unbiasedDepth = 1.0;
    return;
  }
  // Along a silhouette a face seen from the front and one seen from behind overlap at nearly one
  // depth, and the one seen from behind is nearly edge-on: its depth changes fast across the
  // screen, so the device's snapping of corners to its sub-pixel grid moves its depth a lot, and
  // it could come out in front as a red speck on the outline of a closed mesh. Faces seen from
  // behind are therefore pushed back by their own depth change over a pixel (a slope-scaled
  // bias, per face, which the pipeline's depth bias cannot do) plus a few depth ulps: less than
  // any fold that shows over more than a pixel. Only where such faces are red: elsewhere the
  // nearest face is drawn as the software renderer draws it. The depth the host reads back (for
  // the ghost's tint) is the unbiased one.
  const vec3 ndcA = ndc(a), ndcB = ndc(b), ndcC = ndc(c);
  float bias = 0.0;
  if (back && (view.flags & RENDER_BACK_FACES_RED) != 0u) {
    const vec3 e1 = ndcB - ndcA, e2 = ndcC - ndcA;
    const float det = e1.x * e2.y - e1.y * e2.x;
    const float slope = det != 0.0 ? max(abs(e1.z * e2.y - e2.z * e1.y), abs(e2.z * e1.x - e1.z * e2.x)) / abs(det) : 0.0;
    bias = BACK_FACE_DEPTH_BIAS + slope * view.ndcPerPixel;
  }
  const vec3 q = corner == 0u ? ndcA : (corner == 1u ? ndcB : ndcC);
  unbiasedDepth = q.z;
  gl_Position = vec4(q.xy, min(q.z + bias, MAX_DEPTH), 1.0);
}
