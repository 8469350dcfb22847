#version 450
// A pixel of the mesh: its interpolated colour (grey, or the vertex colours), red when its face
// is seen from behind or flagged, darkened by the face's Lambert factor, and in alpha its depth
// (for the ghost's tint; the depth buffer's may be biased). Written as float: the host rounds to
// bytes as the software renderer does.
#extension GL_GOOGLE_include_directive : require
#include "render_view.glsl"

layout(location = 0) noperspective in vec3 vertexColour;
layout(location = 1) flat in float brightness;
layout(location = 2) flat in uint red;
layout(location = 3) noperspective in float unbiasedDepth;

layout(location = 0) out vec4 colour;

void main() {
  const vec3 base = red != 0u ? view.red : ((view.flags & RENDER_VERTEX_COLOURS) != 0u ? vertexColour : view.grey);
  precise vec3 shaded = base * brightness;
  colour = vec4(shaded, unbiasedDepth);
}
