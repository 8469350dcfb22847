#pragma once
// Triangle-triangle intersection in double precision. Every decision is the sign of an
// orientation determinant (as in Guigue & Devillers 2003): no divisions, no epsilons to tune, and
// coplanar pairs are decided by a 2D test in their common plane instead of falling through the
// 3D one. Float input converted to double makes the determinants accurate far below float
// resolution, though not exact in every case.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace sdm {

/// Whether the closed triangles abc and def share at least one point (touching counts).
/// A triangle whose three corners are collinear (no plane) never intersects anything.
bool trianglesIntersect(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
                        const glm::dvec3& e, const glm::dvec3& f);

/// (b - a) x (c - a): the normal trianglesIntersect measures abc's side by.
inline glm::dvec3 triangleNormalOf(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return glm::cross(b - a, c - a);
}

/// The same, with abc's normal n1 = triangleNormalOf(a, b, c) computed once by a caller that
/// tests one triangle against many.
bool trianglesIntersect(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& n1,
                        const glm::dvec3& d, const glm::dvec3& e, const glm::dvec3& f);

/// Sign of the volume of tetrahedron abcd: > 0 when d lies on the side of plane abc that
/// (b - a) x (c - a) points to.
/// Inline: the intersection test evaluates it up to 18 times per pair, and the flip repair tests
/// pairs by the million.
inline double orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  return glm::dot(glm::cross(b - a, c - a), d - a);
}

}  // namespace sdm
