// trianglesIntersect() on constructed pairs whose answer is known by construction.
#include <catch2/catch.hpp>

#include "geometry/triangle_intersection.h"

using sdm::trianglesIntersect;
using V = glm::dvec3;

namespace {

// Both argument orders and both windings of each triangle must agree.
bool intersectsEveryWay(V a, V b, V c, V d, V e, V f) {
  const bool answer = trianglesIntersect(a, b, c, d, e, f);
  CHECK(trianglesIntersect(d, e, f, a, b, c) == answer);
  CHECK(trianglesIntersect(a, c, b, d, e, f) == answer);
  CHECK(trianglesIntersect(b, c, a, f, e, d) == answer);
  return answer;
}

}  // namespace

TEST_CASE("two triangles piercing each other intersect", "[eval][intersection]") {
  // One in z = 0, the other standing up through its middle.
  CHECK(intersectsEveryWay({0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0.5, 0.5, -1}, {0.5, 0.5, 1}, {1.5, -1, 0.2}));
}

TEST_CASE("parallel and separated triangles do not intersect", "[eval][intersection]") {
  CHECK_FALSE(intersectsEveryWay({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1e-6}, {1, 0, 1e-6}, {0, 1, 1e-6}));
  // Planes cross, but the triangles pass beside each other.
  CHECK_FALSE(intersectsEveryWay({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 2, -1}, {2, 2, 1}, {3, 2, 0}));
  // The line of one passes through the other's plane outside its edges, by a hair.
  CHECK_FALSE(intersectsEveryWay({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5 + 1e-9, 0.5, -1}, {0.5 + 1e-9, 0.5, 1}, {3, 3, 0}));
}

TEST_CASE("coplanar triangles: overlap, containment, touching and apart", "[eval][intersection]") {
  const V a{0, 0, 0}, b{4, 0, 0}, c{0, 4, 0};
  CHECK(intersectsEveryWay(a, b, c, {1, 1, 0}, {5, 1, 0}, {1, 5, 0}));        // overlapping
  CHECK(intersectsEveryWay(a, b, c, {0.5, 0.5, 0}, {1, 0.5, 0}, {0.5, 1, 0}));  // one inside the other
  CHECK(intersectsEveryWay(a, b, c, {2, 2, 0}, {4, 4, 0}, {2, 4, 0}));          // a corner on an edge
  CHECK(intersectsEveryWay(a, b, c, {4, 0, 0}, {6, 0, 0}, {5, -2, 0}));         // sharing one corner point
  CHECK_FALSE(intersectsEveryWay(a, b, c, {3, 3, 0}, {6, 3, 0}, {3, 6, 0}));    // apart, across the hypotenuse
  CHECK_FALSE(intersectsEveryWay(a, b, c, {-1, -1, 0}, {-3, -1, 0}, {-1, -3, 0}));
}

TEST_CASE("touching counts: a corner on a face, an edge across an edge", "[eval][intersection]") {
  const V a{0, 0, 0}, b{2, 0, 0}, c{0, 2, 0};
  CHECK(intersectsEveryWay(a, b, c, {0.5, 0.5, 0}, {0.5, 0.5, 1}, {1, 0.5, 1}));  // corner on the face
  CHECK(intersectsEveryWay(a, b, c, {1, -1, 0}, {1, 1, 0}, {1, 0, 1}));           // edge in the plane, crossing
  CHECK(intersectsEveryWay(a, b, c, {1, 0, 0}, {1, -1, 1}, {1, -1, -1}));         // corner on an edge
  CHECK_FALSE(intersectsEveryWay(a, b, c, {0.5, 0.5, 1e-9}, {0.5, 0.5, 1}, {1, 0.5, 1}));
}

TEST_CASE("triangles without area never intersect", "[eval][intersection]") {
  CHECK_FALSE(trianglesIntersect({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
}
