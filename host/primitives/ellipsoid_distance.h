#pragma once
// Closest point on an axis-aligned ellipsoid, after D. Eberly, "Distance from a Point to an
// Ellipse, an Ellipsoid, or a Hyperellipsoid" (Geometric Tools, 2013): the closest point solves
// a monotone equation in one unknown whose root is bracketed and found by bisection, so the
// method cannot diverge. Queries at the centre, on an axis or on a principal plane take the
// special branches of the paper.
#include <glm/vec3.hpp>

namespace sdm {

/// The point of the ellipsoid (x/a)^2 + (y/b)^2 + (z/c)^2 = 1 closest to `query`, both relative
/// to the centre; `semiAxes` all positive. Works for queries inside and outside.
glm::dvec3 closestPointOnEllipsoid(const glm::dvec3& semiAxes, const glm::dvec3& query);

}  // namespace sdm
