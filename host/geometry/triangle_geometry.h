#pragma once
// Closed-form geometry of single triangles: closest points, normals, areas.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <optional>

namespace sdm {

struct ClosestOnTriangle {
  glm::vec3 point{0.0f};
  glm::vec3 bary{1.0f, 0.0f, 0.0f};  // weights of a, b, c
  float distanceSquared = 0.0f;
};

/// The point of triangle abc closest to p (Ericson, Real-Time Collision Detection, 5.1.5),
/// with its barycentric coordinates. Exact for degenerate triangles too. Inline: the distance
/// searches call it in their innermost loops.
inline ClosestOnTriangle closestPointOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  auto result = [&p](const glm::vec3& q, float u, float v, float w) {
    const glm::vec3 d = p - q;
    return ClosestOnTriangle{q, {u, v, w}, glm::dot(d, d)};
  };
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0f && d2 <= 0.0f) return result(a, 1, 0, 0);
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0f && d4 <= d3) return result(b, 0, 1, 0);
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) {
    const float v = d1 / (d1 - d3);
    return result(a + v * ab, 1 - v, v, 0);
  }
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0f && d5 <= d6) return result(c, 0, 0, 1);
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) {
    const float w = d2 / (d2 - d6);
    return result(a + w * ac, 1 - w, 0, w);
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f) {
    const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return result(b + w * (c - b), 0, 1 - w, w);
  }
  const float denominator = 1.0f / (va + vb + vc);
  const float v = vb * denominator, w = vc * denominator;
  return result(a + ab * v + ac * w, 1 - v - w, v, w);
}

/// Unnormalized normal: (b - a) x (c - a), twice the area in length.
inline glm::vec3 triangleAreaVector(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return glm::cross(b - a, c - a);
}

inline float triangleArea(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return 0.5f * glm::length(triangleAreaVector(a, b, c));
}

/// Unit normal, or (0, 0, 0) for a triangle without area.
inline glm::vec3 triangleNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 n = triangleAreaVector(a, b, c);
  const float length = glm::length(n);
  return length > 0.0f ? n / length : glm::vec3(0.0f);
}

/// True when the triangle repeats a vertex or is thinner than 1e-6 of its longest edge: its
/// normal's direction is then not defined in float. The one rule of `sdm info`, the fit's quality
/// figures and the target preparation. Written so that NaN comes out degenerate too.
inline bool isDegenerateTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const double twiceArea = glm::length(glm::cross(b - a, c - a));
  const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  return !(twiceArea > 1e-6 * longest * longest);
}

struct RayTriangleHit {
  double t = 0.0;        // along the ray, in units of its direction
  double u = 0.0, v = 0.0;  // weights of b and c (a's is 1 - u - v)
};

/// Where the ray o + t d meets triangle abc, edges included (Moller & Trumbore 1997, in double,
/// any t): nothing for a miss or a ray parallel to the triangle's plane. Every machine computes
/// the same bits, which Embree's hits (one code path per instruction set) do not.
inline std::optional<RayTriangleHit> rayTriangleHit(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a,
                                                    const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (!(det != 0.0)) return std::nullopt;
  const double inverse = 1.0 / det;
  const glm::dvec3 s = o - a;
  const double u = glm::dot(s, p) * inverse;
  if (!(u >= 0.0 && u <= 1.0)) return std::nullopt;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(d, q) * inverse;
  if (!(v >= 0.0 && u + v <= 1.0)) return std::nullopt;
  return RayTriangleHit{glm::dot(e2, q) * inverse, u, v};
}

}  // namespace sdm
