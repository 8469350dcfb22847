#include "render/rasterizer.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/camera.h"
#include "render/ghost_tint.h"
#include "render/palette.h"

namespace sdm {
namespace {

using palette::kBackground, palette::kGrey, palette::kRed;

// Twice the signed area of (a, b, p). Evaluated from the lexicographically smaller endpoint, so
// that the two triangles sharing an edge get exactly opposite values: no pixel centre on a shared
// edge falls through both (a face behind would show through as a red speck).
float edgeFunction(const glm::vec3& a, const glm::vec3& b, float px, float py) {
  const bool swapped = b.x < a.x || (b.x == a.x && b.y < a.y);
  const glm::vec3& p = swapped ? b : a;
  const glm::vec3& q = swapped ? a : b;
  const float e = (q.x - p.x) * (py - p.y) - (q.y - p.y) * (px - p.x);
  return swapped ? -e : e;
}

// Rasterizes every triangle, calling shade(face, bary, x, y) where it is the nearest so far.
template <typename Shade>
void rasterize(const RenderMesh& mesh, const Camera& camera, int size, std::vector<float>& depth, Shade shade) {
  std::vector<glm::vec3> screen(mesh.positions.size());
  for (std::size_t i = 0; i < screen.size(); ++i) screen[i] = camera.project(mesh.positions[i]);
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 a = screen[t.x], b = screen[t.y], c = screen[t.z];
    const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area == 0.0f || !std::isfinite(area)) continue;
    const float orientation = area > 0.0f ? 1.0f : -1.0f;  // back faces wind the other way
    const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}))));
    const int x1 = std::min(size - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}))));
    const int y1 = std::min(size - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float px = float(x) + 0.5f, py = float(y) + 0.5f;
        const float e0 = orientation * edgeFunction(b, c, px, py);
        const float e1 = orientation * edgeFunction(c, a, px, py);
        const float e2 = orientation * edgeFunction(a, b, px, py);
        if (e0 < 0.0f || e1 < 0.0f || e2 < 0.0f) continue;
        const float sum = e0 + e1 + e2;
        if (!(sum > 0.0f)) continue;
        const glm::vec3 w(e0 / sum, e1 / sum, e2 / sum);
        const float z = w.x * a.z + w.y * b.z + w.z * c.z;
        float& stored = depth[std::size_t(y) * size + x];
        if (z >= stored) continue;
        stored = z;
        shade(f, w, x, y);
      }
  }
}

}  // namespace

std::vector<View> standardViews(int count, UpAxis up) {
  // Written for z up (sdm's primitives); other axes are a rotation of the same set. Front looks
  // along +y, so x runs to the right as in the primitives' own descriptions.
  const std::vector<View> zUp = {
      {"front", {0, 1, 0}, {0, 0, 1}},   {"side", {-1, 0, 0}, {0, 0, 1}},
      {"top", {0, 0, -1}, {0, 1, 0}},    {"three-quarter", glm::normalize(glm::vec3(-1, 1, -0.6f)), {0, 0, 1}},
      {"back", {0, -1, 0}, {0, 0, 1}},   {"bottom", {0, 0, 1}, {0, -1, 0}}};
  const auto rotate = [up](glm::vec3 v) {
    if (up == UpAxis::Y) return glm::vec3(v.x, v.z, -v.y);  // z -> y, y -> -z
    if (up == UpAxis::X) return glm::vec3(v.z, v.x, v.y);   // z -> x, x -> y, y -> z
    return v;
  };
  std::vector<View> views;
  for (int i = 0; i < std::clamp(count, 1, int(zUp.size())); ++i)
    views.push_back({zUp[i].name, rotate(zUp[i].direction), rotate(zUp[i].up)});
  return views;
}

Framing frameAll(std::span<const glm::vec3> positions) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  Framing framing;
  if (positions.empty()) return framing;
  framing.centre = 0.5f * (lo + hi);
  // The farthest point from the box centre: every view sees all of it, and a round shape fills
  // the picture (half the box diagonal would leave a sphere at 58 % of the width).
  float farthest = 0.0f;
  for (const glm::vec3& p : positions) farthest = std::max(farthest, glm::length(p - framing.centre));
  framing.radius = farthest > 0.0f ? farthest : 1.0f;
  return framing;
}

Image renderView(const RenderMesh& mesh, const View& view, const Framing& framing, int size, const RenderMesh* ghost) {
  const Camera camera = cameraFor(view, framing, size);
  Image image(size, size, kBackground);
  std::vector<float> depth(std::size_t(size) * size, std::numeric_limits<float>::infinity());
  rasterize(mesh, camera, size, depth, [&](std::uint32_t f, const glm::vec3& w, int x, int y) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 n = glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]);
    const float length = glm::length(n);
    const bool back = glm::dot(n, camera.forward) > 0.0f;
    glm::vec3 base = kGrey;
    if (!mesh.vertexColours.empty())
      base = w.x * mesh.vertexColours[t.x] + w.y * mesh.vertexColours[t.y] + w.z * mesh.vertexColours[t.z];
    if ((back && mesh.backFacesRed) || (!mesh.redFaces.empty() && mesh.redFaces[f])) base = kRed;
    const float lambert = length > 0.0f ? std::fabs(glm::dot(n / length, camera.light)) : 1.0f;
    image.set(x, y, base * (1.0f - mesh.shading + mesh.shading * lambert));
  });
  if (ghost && !ghost->triangles.empty()) {
    // Within 1 % of the framing radius the ghost is the mesh's own surface: left out.
    std::vector<float> ghostDepth(std::size_t(size) * size, std::numeric_limits<float>::infinity());
    rasterize(*ghost, camera, size, ghostDepth, [](std::uint32_t, const glm::vec3&, int, int) {});
    tintGhost(image, depth, ghostDepth, 0.01f * framing.radius);
  }
  return image;
}

Image renderViews(const RenderMesh& mesh, const std::vector<View>& views, const Framing& framing, int size,
                  const RenderMesh* ghost) {
  Image row(size * int(views.size()), size, kBackground);
  for (std::size_t i = 0; i < views.size(); ++i) row.paste(renderView(mesh, views[i], framing, size, ghost), int(i) * size, 0);
  return row;
}

}  // namespace sdm
