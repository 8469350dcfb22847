#include "render/rasterizer.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sdm {
namespace {

const glm::vec3 kBackground(1.0f), kGrey(0.78f), kRed(0.9f, 0.1f, 0.08f), kGhost(0.35f, 0.55f, 0.95f);

struct Camera {
  glm::vec3 right, up, forward, centre;
  float pixelsPerUnit, half;
  glm::vec3 project(const glm::vec3& p) const {  // pixel x, pixel y, depth
    const glm::vec3 d = p - centre;
    return {half + glm::dot(d, right) * pixelsPerUnit, half - glm::dot(d, up) * pixelsPerUnit, glm::dot(d, forward)};
  }
};

Camera cameraFor(const View& view, const Framing& framing, int size) {
  Camera c;
  c.forward = glm::normalize(view.direction);
  c.right = glm::normalize(glm::cross(c.forward, view.up));
  c.up = glm::cross(c.right, c.forward);
  c.centre = framing.centre;
  c.half = 0.5f * float(size);
  c.pixelsPerUnit = 0.95f * c.half / std::max(framing.radius, 1e-30f);
  return c;
}

// Rasterizes every triangle, calling shade(face, bary, depth, x, y) where it is the nearest so far.
template <typename Shade>
void rasterize(const RenderMesh& mesh, const Camera& camera, int size, std::vector<float>& depth, Shade shade) {
  std::vector<glm::vec3> screen(mesh.positions.size());
  for (std::size_t i = 0; i < screen.size(); ++i) screen[i] = camera.project(mesh.positions[i]);
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 a = screen[t.x], b = screen[t.y], c = screen[t.z];
    const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area == 0.0f || !std::isfinite(area)) continue;
    const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}))));
    const int x1 = std::min(size - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}))));
    const int y1 = std::min(size - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float px = float(x) + 0.5f, py = float(y) + 0.5f;
        const float w0 = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) / area;
        const float w1 = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) / area;
        const float w2 = 1.0f - w0 - w1;
        if (w0 < 0.0f || w1 < 0.0f || w2 < 0.0f) continue;
        const float z = w0 * a.z + w1 * b.z + w2 * c.z;
        float& stored = depth[std::size_t(y) * size + x];
        if (z >= stored) continue;
        stored = z;
        shade(f, glm::vec3(w0, w1, w2), x, y);
      }
  }
}

}  // namespace

std::vector<View> standardViews(int count) {
  const std::vector<View> all = {
      {"front", {0, 0, -1}, {0, 1, 0}},  {"side", {-1, 0, 0}, {0, 1, 0}}, {"top", {0, -1, 0}, {0, 0, -1}},
      {"three-quarter", glm::normalize(glm::vec3(-1, -0.6f, -1)), {0, 1, 0}}, {"back", {0, 0, 1}, {0, 1, 0}},
      {"bottom", {0, 1, 0}, {0, 0, 1}}};
  return {all.begin(), all.begin() + std::clamp(count, 1, int(all.size()))};
}

Framing frameAll(std::span<const glm::vec3> positions) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  Framing framing;
  framing.centre = 0.5f * (lo + hi);
  framing.radius = 0.5f * glm::length(hi - lo);
  return framing;
}

Image renderView(const RenderMesh& mesh, const View& view, const Framing& framing, int size, const RenderMesh* ghost) {
  const Camera camera = cameraFor(view, framing, size);
  Image image(size, size, kBackground);
  const glm::vec3 light = glm::normalize(-camera.forward + 0.5f * camera.up + 0.3f * camera.right);
  std::vector<float> depth(std::size_t(size) * size, std::numeric_limits<float>::infinity());
  rasterize(mesh, camera, size, depth, [&](std::uint32_t f, const glm::vec3& w, int x, int y) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 n = glm::normalize(glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]));
    const bool back = glm::dot(n, camera.forward) > 0.0f;
    glm::vec3 base = kGrey;
    if (!mesh.vertexColours.empty())
      base = w.x * mesh.vertexColours[t.x] + w.y * mesh.vertexColours[t.y] + w.z * mesh.vertexColours[t.z];
    if (back || (!mesh.redFaces.empty() && mesh.redFaces[f])) base = kRed;
    const float lambert = std::fabs(glm::dot(n, light));
    image.set(x, y, base * (0.35f + 0.65f * lambert));
  });
  if (ghost && !ghost->triangles.empty()) {
    // The ghost is blended over whatever it hides or covers: faint, never hiding the fit.
    std::vector<float> ghostDepth(std::size_t(size) * size, std::numeric_limits<float>::infinity());
    std::vector<std::uint8_t> covered(std::size_t(size) * size, 0);
    rasterize(*ghost, camera, size, ghostDepth, [&](std::uint32_t, const glm::vec3&, int x, int y) {
      covered[std::size_t(y) * size + x] = 1;
    });
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const std::size_t i = std::size_t(y) * size + x;
        if (!covered[i]) continue;
        const float opacity = ghostDepth[i] < depth[i] ? 0.25f : 0.12f;
        image.set(x, y, (1.0f - opacity) * image.get(x, y) + opacity * kGhost);
      }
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
