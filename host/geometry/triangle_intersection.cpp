#include "geometry/triangle_intersection.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <array>
#include <cmath>

namespace sdm {
namespace {

using Triangle = std::array<glm::dvec3, 3>;
using Triangle2 = std::array<glm::dvec2, 3>;

int sign(double x) { return (x > 0.0) - (x < 0.0); }

// ---- 2D predicates, for pairs that lie in one plane ----

double orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// c is known to be on the line ab: is it between a and b?
bool withinBox(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y && c.y <= std::max(a.y, b.y);
}

// Closed segments pq and rs share a point.
bool segmentsIntersect2d(const glm::dvec2& p, const glm::dvec2& q, const glm::dvec2& r, const glm::dvec2& s) {
  const int d1 = sign(orient2d(r, s, p)), d2 = sign(orient2d(r, s, q));
  const int d3 = sign(orient2d(p, q, r)), d4 = sign(orient2d(p, q, s));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && withinBox(r, s, p)) || (d2 == 0 && withinBox(r, s, q)) || (d3 == 0 && withinBox(p, q, r)) ||
         (d4 == 0 && withinBox(p, q, s));
}

// p lies in the closed triangle t (either winding).
bool pointInTriangle2d(const glm::dvec2& p, const Triangle2& t) {
  const int o1 = sign(orient2d(t[0], t[1], p)), o2 = sign(orient2d(t[1], t[2], p)), o3 = sign(orient2d(t[2], t[0], p));
  return (o1 >= 0 && o2 >= 0 && o3 >= 0) || (o1 <= 0 && o2 <= 0 && o3 <= 0);
}

// Drops the coordinate along which `normal` is largest: the projection that keeps a triangle with
// this normal as large as possible (and never degenerate). Dropping a coordinate is exact.
struct Projection {
  int u = 0, v = 1;
  explicit Projection(const glm::dvec3& normal) {
    const glm::dvec3 n = glm::abs(normal);
    if (n.x >= n.y && n.x >= n.z) u = 1, v = 2;
    else if (n.y >= n.z) u = 2, v = 0;
  }
  glm::dvec2 operator()(const glm::dvec3& p) const { return {p[u], p[v]}; }
  Triangle2 operator()(const Triangle& t) const { return {(*this)(t[0]), (*this)(t[1]), (*this)(t[2])}; }
};

bool segmentMeetsTriangle2d(const glm::dvec2& p, const glm::dvec2& q, const Triangle2& t) {
  if (pointInTriangle2d(p, t) || pointInTriangle2d(q, t)) return true;
  for (int k = 0; k < 3; ++k)
    if (segmentsIntersect2d(p, q, t[k], t[(k + 1) % 3])) return true;
  return false;
}

bool trianglesIntersect2d(const Triangle2& a, const Triangle2& b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (segmentsIntersect2d(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3])) return true;
  // No edges cross: either one contains the other, or they are apart.
  return pointInTriangle2d(a[0], b) || pointInTriangle2d(b[0], a);
}

// ---- 3D ----

// Closed segment pq against closed triangle t, given the signs of p and q relative to t's plane
// (computed once per vertex by the caller, so that every edge of a triangle agrees on them).
bool segmentMeetsTriangle(const glm::dvec3& p, const glm::dvec3& q, int sp, int sq, const Triangle& t,
                          const glm::dvec3& normal) {
  if (sp * sq > 0) return false;
  if (sp == 0 && sq == 0) {
    const Projection project(normal);
    return segmentMeetsTriangle2d(project(p), project(q), project(t));
  }
  // The segment crosses (or touches) the plane at one point. The line pq passes through the closed
  // triangle exactly when it turns the same way around all three edge lines (Plucker signs).
  const int o1 = sign(orient3d(p, q, t[0], t[1]));
  const int o2 = sign(orient3d(p, q, t[1], t[2]));
  const int o3 = sign(orient3d(p, q, t[2], t[0]));
  return (o1 >= 0 && o2 >= 0 && o3 >= 0) || (o1 <= 0 && o2 <= 0 && o3 <= 0);
}

}  // namespace

bool trianglesIntersect(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
                        const glm::dvec3& e, const glm::dvec3& f) {
  return trianglesIntersect(a, b, c, triangleNormalOf(a, b, c), d, e, f);
}

bool trianglesIntersect(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& n1,
                        const glm::dvec3& d, const glm::dvec3& e, const glm::dvec3& f) {
  const Triangle t1{a, b, c}, t2{d, e, f};
  if (n1 == glm::dvec3(0.0)) return false;

  // Sides of each triangle's corners relative to the other's plane: all strictly on one side
  // means apart (the test that rejects almost every candidate pair). orient3d(a, b, c, p) is
  // dot(n1, p - a). The second triangle's corners go first: that needs no second normal.
  std::array<int, 3> s1{}, s2{};
  for (int k = 0; k < 3; ++k) s2[k] = sign(glm::dot(n1, t2[k] - a));
  if (s2[0] == s2[1] && s2[1] == s2[2] && s2[0] != 0) return false;
  const glm::dvec3 n2 = triangleNormalOf(d, e, f);
  if (n2 == glm::dvec3(0.0)) return false;
  for (int k = 0; k < 3; ++k) s1[k] = sign(glm::dot(n2, t1[k] - d));
  if (s1[0] == s1[1] && s1[1] == s1[2] && s1[0] != 0) return false;

  const bool coplanar = (s1[0] == 0 && s1[1] == 0 && s1[2] == 0) || (s2[0] == 0 && s2[1] == 0 && s2[2] == 0);
  if (coplanar) {
    const Projection project(n1);
    return trianglesIntersect2d(project(t1), project(t2));
  }
  // Not coplanar: the intersection, if any, is a segment of the planes' common line whose ends lie
  // on edges, so some edge of one triangle meets the other triangle.
  for (int k = 0; k < 3; ++k) {
    const int next = (k + 1) % 3;
    if (segmentMeetsTriangle(t1[k], t1[next], s1[k], s1[next], t2, n2)) return true;
    if (segmentMeetsTriangle(t2[k], t2[next], s2[k], s2[next], t1, n1)) return true;
  }
  return false;
}

}  // namespace sdm
