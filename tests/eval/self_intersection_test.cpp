// findSelfIntersections() on meshes built to have none, a known number, or many.
#include <catch2/catch.hpp>

#include <algorithm>

#include "core/random.h"
#include "geometry/self_intersection.h"
#include "geometry/triangle_intersection.h"
#include "primitives/primitives.h"

using namespace sdm;

namespace {

// An icosphere of level 3 with every vertex moved by up to about one edge length: faces cross.
std::vector<glm::vec3> crumpled(const Mesh& sphere) {
  std::vector<glm::vec3> p = sphere.positions;
  Random random(11);
  for (glm::vec3& v : p)
    v += 0.3f * glm::vec3(float(random.uniform() - 0.5), float(random.uniform() - 0.5), float(random.uniform() - 0.5));
  return p;
}

std::size_t countPairs(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles) {
  const TriangleScene scene(positions, triangles);
  return findSelfIntersections(scene).size();
}

}  // namespace

TEST_CASE("two crossing triangles make one pair; sharing a vertex makes none", "[eval][self-intersection]") {
  std::vector<glm::vec3> p = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0.5f, 0.5f, -1}, {0.5f, 0.5f, 1}, {1.5f, -1, 0.2f}};
  CHECK(countPairs(p, {{0, 1, 2}, {3, 4, 5}}) == 1);
  // Folded onto each other but sharing vertex 0: never reported.
  CHECK(countPairs(p, {{0, 1, 2}, {0, 2, 1}}) == 0);
  // Two parallel triangles.
  std::vector<glm::vec3> q = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0.1f}, {1, 0, 0.1f}, {0, 1, 0.1f}};
  CHECK(countPairs(q, {{0, 1, 2}, {3, 4, 5}}) == 0);
  // Coplanar and overlapping.
  std::vector<glm::vec3> r = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0.5f, 0.5f, 0}, {3, 0.5f, 0}, {0.5f, 3, 0}};
  CHECK(countPairs(r, {{0, 1, 2}, {3, 4, 5}}) == 1);
}

TEST_CASE("an icosphere has no self-intersections", "[eval][self-intersection]") {
  const Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L4"));
  CHECK(countPairs(sphere.positions, sphere.triangles) == 0);
}

TEST_CASE("a vertex pushed through the opposite side makes its faces cross the sphere", "[eval][self-intersection]") {
  Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L3"));
  sphere.positions[0] *= -1.3f;
  const TriangleScene scene(sphere.positions, sphere.triangles);
  const std::vector<FacePair> pairs = findSelfIntersections(scene);
  CHECK(pairs.size() >= 6);  // each of the vertex's faces crosses the far side at least once
  for (const FacePair& pair : pairs) {
    CHECK(pair.first < pair.second);
    const glm::uvec3 s = sphere.triangles[pair.first], t = sphere.triangles[pair.second];
    const bool touchesMoved = s.x == 0 || s.y == 0 || s.z == 0 || t.x == 0 || t.y == 0 || t.z == 0;
    CHECK(touchesMoved);  // only the moved vertex's faces left the surface
  }
  CHECK(std::is_sorted(pairs.begin(), pairs.end()));
}

TEST_CASE("the candidate search finds every pair a brute-force search finds", "[eval][self-intersection]") {
  const Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L3"));
  const std::vector<glm::vec3> p = crumpled(sphere);
  const auto& t = sphere.triangles;
  std::vector<FacePair> brute;
  for (std::uint32_t f = 0; f < t.size(); ++f)
    for (std::uint32_t g = f + 1; g < t.size(); ++g) {
      bool shared = false;
      for (int i = 0; i < 3; ++i) shared |= t[f][i] == t[g].x || t[f][i] == t[g].y || t[f][i] == t[g].z;
      if (!shared && trianglesIntersect(glm::dvec3(p[t[f].x]), glm::dvec3(p[t[f].y]), glm::dvec3(p[t[f].z]),
                                        glm::dvec3(p[t[g].x]), glm::dvec3(p[t[g].y]), glm::dvec3(p[t[g].z])))
        brute.emplace_back(f, g);
    }
  const TriangleScene scene(p, t);
  REQUIRE(brute.size() > 20);
  CHECK(findSelfIntersections(scene) == brute);
}

TEST_CASE("the search over some faces finds exactly the pairs that involve them", "[eval][self-intersection]") {
  const Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L3"));
  const TriangleScene scene(crumpled(sphere), sphere.triangles);
  const std::vector<FacePair> all = findSelfIntersections(scene);
  // Every seventh face, listed twice and out of order.
  std::vector<std::uint32_t> some;
  for (std::uint32_t f = 0; f < sphere.triangles.size(); f += 7) some.push_back(f);
  std::vector<std::uint32_t> listed(some.rbegin(), some.rend());
  listed.insert(listed.end(), some.begin(), some.end());
  std::vector<FacePair> expected;
  for (const FacePair& pair : all)
    if (pair.first % 7 == 0 || pair.second % 7 == 0) expected.push_back(pair);
  REQUIRE(expected.size() > 5);
  CHECK(findSelfIntersections(scene, listed) == expected);
}
