#pragma once
// The convex hull of a point set (CGAL's quickhull): the last resort for a proxy, always one
// closed genus-0 piece.
#include <span>

#include <glm/vec3.hpp>

#include "target/triangle_soup.h"

namespace sdm {

TriangleSoup convexHull(std::span<const glm::vec3> points);

}  // namespace sdm
