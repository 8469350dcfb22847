// What render.vert and render.frag share: one view of the picture (the camera of
// host/render/rasterizer.cpp, its light, the palette) as push constants, which the host fills
// as RenderPush (host/render/vulkan_renderer.cpp, static_asserted against this layout). Each
// vec3 shares its 16 bytes with the scalar after it.
#ifndef SDM_RENDER_VIEW_GLSL
#define SDM_RENDER_VIEW_GLSL

// RenderPush.flags
const uint RENDER_VERTEX_COLOURS = 1u;  // colours[] holds one colour per vertex; else grey
const uint RENDER_RED_FACES = 2u;       // redFaces[] holds one byte per face, non-zero: red
const uint RENDER_BACK_FACES_RED = 4u;  // a face seen from behind is red

layout(push_constant, std430) uniform RenderPush {
  vec3 right;    // camera axes, as rasterizer.cpp's Camera
  float shading;       // RenderMesh::shading
  vec3 up;
  float ndcPerPixel;   // one pixel in normalized device x or y: 2 / view size
  vec3 forward;  // from the camera into the scene
  float depthPerUnit;  // world units along forward to depth: 1 / (2 * depth extent), 0.5 at the centre
  vec3 centre;   // the framing ball's centre
  float ndcPerUnit;    // world units to normalized device x and y: 0.95 / framing radius
  vec3 light;    // unit direction toward the light
  uint flags;
  vec3 grey;     // the plain surface colour
  float unused0;
  vec3 red;      // back-facing and flagged faces
  float unused1;
} view;

#endif
