#include "io/ear_clipping.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <numbers>

#include <glm/geometric.hpp>

namespace sdm {
namespace {

double cross(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Inside or on the border of the counter-clockwise triangle (a, b, c).
bool inTriangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

}  // namespace

bool projectOntoPolygonPlane(std::span<const std::uint32_t> polygon, std::span<const glm::vec3> positions,
                             std::vector<glm::dvec2>& projected) {
  const std::size_t n = polygon.size();
  glm::dvec3 normal(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 p(positions[polygon[i]]), q(positions[polygon[(i + 1) % n]]);
    normal += glm::dvec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x), (p.x - q.x) * (p.y + q.y));
  }
  const double length = glm::length(normal);
  if (!(length > 0.0)) return false;
  normal /= length;
  const glm::dvec3 helper = std::fabs(normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(helper, normal)), v = glm::cross(normal, u);
  projected.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 p(positions[polygon[i]]);
    projected[i] = {glm::dot(p, u), glm::dot(p, v)};
  }
  return true;
}

bool isConvexPolygon(std::span<const glm::dvec2> corners) {
  const std::size_t n = corners.size();
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 a = corners[(i + n - 1) % n], b = corners[i], c = corners[(i + 1) % n];
    if (cross(a, b, c) < 0.0) return false;
    if (n <= 4) continue;  // a quad that turns left everywhere winds once
    const glm::dvec2 in = b - a, out = c - b;
    turning += std::atan2(in.x * out.y - in.y * out.x, glm::dot(in, out));
  }
  return turning < 3.0 * std::numbers::pi;  // 2 pi once round; a star that winds twice has 4 pi
}

bool clipEars(std::span<const glm::dvec2> corners, std::vector<glm::uvec3>& triangles) {
  const std::size_t n = corners.size();
  if (n < 3) return true;
  const std::size_t start = triangles.size();
  std::vector<std::uint32_t> prev(n), next(n);
  for (std::uint32_t i = 0; i < n; ++i) prev[i] = std::uint32_t((i + n - 1) % n), next[i] = std::uint32_t((i + 1) % n);
  auto isReflex = [&](std::uint32_t i) { return cross(corners[prev[i]], corners[i], corners[next[i]]) < 0.0; };
  std::vector<std::uint32_t> reflex;  // corners that turn right: only they can lie inside an ear
  for (std::uint32_t i = 0; i < n; ++i)
    if (isReflex(i)) reflex.push_back(i);
  auto isEar = [&](std::uint32_t b, bool allowFlat) {
    const std::uint32_t a = prev[b], c = next[b];
    const double area = cross(corners[a], corners[b], corners[c]);
    if (allowFlat ? area < 0.0 : !(area > 0.0)) return false;
    for (const std::uint32_t r : reflex) {
      if (r == a || r == b || r == c) continue;
      if (corners[r] == corners[a] || corners[r] == corners[b] || corners[r] == corners[c]) continue;
      if (inTriangle(corners[r], corners[a], corners[b], corners[c])) return false;
    }
    return true;
  };
  std::size_t left = n;
  std::uint32_t at = 0;
  // The next ear from `at` on, preferring one with area; a flat one (collinear corners) only
  // when none has.
  auto findEar = [&]() -> std::optional<std::uint32_t> {
    for (const bool allowFlat : {false, true}) {
      std::uint32_t candidate = at;
      for (std::size_t tried = 0; tried < left; ++tried, candidate = next[candidate])
        if (isEar(candidate, allowFlat)) return candidate;
    }
    return std::nullopt;
  };
  while (left > 3) {
    const std::optional<std::uint32_t> ear = findEar();
    if (!ear) {
      triangles.resize(start);
      return false;
    }
    const std::uint32_t a = prev[*ear], c = next[*ear];
    triangles.emplace_back(a, *ear, c);
    next[a] = c, prev[c] = a;
    --left;
    at = c;
    std::erase_if(reflex, [&](std::uint32_t r) { return r == a || r == c || r == *ear; });
    if (isReflex(a)) reflex.push_back(a);
    if (isReflex(c)) reflex.push_back(c);
  }
  triangles.emplace_back(prev[at], at, next[at]);
  return true;
}

}  // namespace sdm
