// TriangleScene's queries: the early-stopping ones against the closest-point query ("some face
// closer than r" must say the same as "the closest face within r exists", also for radii at a
// point's exact distance), and answers that do not depend on the order Embree visits faces in.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "geometry/triangle_geometry.h"
#include "geometry/triangle_scene.h"
#include "support/test_meshes.h"

using namespace sdm;

TEST_CASE("anyCloserThan agrees with closestPoint within the same radius", "[geometry][scene]") {
  const Mesh torus = test::torus(16, 24);
  const TriangleScene scene(torus.positions, torus.triangles);
  std::mt19937 random(5);
  std::uniform_real_distribution<float> where(-2.0f, 2.0f), radius(0.0f, 0.6f);
  int near = 0, far = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 p(where(random), where(random), 0.5f * where(random));
    const float r = radius(random);
    const bool any = scene.anyCloserThan(p, r);
    CHECK(any == scene.closestPoint(p, r).valid);
    (any ? near : far) += 1;
    // At exactly the closest distance nothing is closer; just beyond it something is.
    const float d = scene.closestPoint(p).distance;
    CHECK_FALSE(scene.anyCloserThan(p, d));
    CHECK(scene.anyCloserThan(p, d * 1.001f + 1e-6f));
  }
  CHECK(near > 100);
  CHECK(far > 100);
}

TEST_CASE("closestUnlessCloserThan stops at a near face and is closestPoint otherwise", "[geometry][scene]") {
  const Mesh torus = test::torus(16, 24);
  const TriangleScene scene(torus.positions, torus.triangles);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> where(-2.0f, 2.0f), radius(0.0f, 0.6f);
  int stopped = 0, searched = 0, missed = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 p(where(random), where(random), 0.5f * where(random));
    const float near = radius(random), within = near + radius(random);
    const SurfaceHit hit = scene.closestUnlessCloserThan(p, near, within);
    if (scene.anyCloserThan(p, near)) {
      REQUIRE(hit.valid);
      CHECK(hit.distance < near);
      ++stopped;
      continue;
    }
    const SurfaceHit closest = scene.closestPoint(p, within);
    REQUIRE(hit.valid == closest.valid);
    if (!hit.valid) {
      ++missed;
      continue;
    }
    CHECK(hit.distance == closest.distance);
    CHECK(hit.distance >= near);
    ++searched;
  }
  CHECK(stopped > 100);
  CHECK(searched > 100);
  CHECK(missed > 100);
}

// The search passes over faces whose plane lies beyond its ball. Slivers (a corner up to 1e-8 of
// an edge off the line of the other two) and points on or just off a face's plane must still find
// what measuring every face finds, to the last bit; with no slack on the plane test they do not.
TEST_CASE("closestPoint finds the distance that measuring every face finds, slivers included", "[geometry][scene]") {
  std::mt19937 random(11);
  std::uniform_real_distribution<float> where(-1.0f, 1.0f), unit(0.0f, 1.0f);
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
  auto add = [&](const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const auto first = std::uint32_t(positions.size());
    positions.insert(positions.end(), {a, b, c});
    triangles.push_back({first, first + 1, first + 2});
  };
  const auto point = [&] { return glm::vec3(where(random), where(random), where(random)); };
  for (int i = 0; i < 150; ++i) {
    const glm::vec3 a = point(), b = point();
    add(a, b, point());
    // A sliver: its third corner a hair off the line through a and b.
    const float hair = std::pow(10.0f, -2.0f - 6.0f * unit(random));
    add(a + 0.1f * point(), b, a + unit(random) * (b - a) + hair * point());
  }
  const TriangleScene scene(positions, triangles);
  auto measured = [&](const glm::vec3& p) {
    float best = std::numeric_limits<float>::infinity();
    for (const glm::uvec3& t : triangles)
      best = std::min(best, closestPointOnTriangle(p, positions[t.x], positions[t.y], positions[t.z]).distanceSquared);
    return std::sqrt(best);
  };
  int onPlanes = 0;
  for (int i = 0; i < 4000; ++i) {
    glm::vec3 p = point();
    if (i % 2 == 0) {  // on a face's plane or a little off it
      const glm::uvec3 t = triangles[std::size_t(random() % triangles.size())];
      const float u = unit(random), v = unit(random) * (1.0f - u);
      const glm::vec3 n = triangleNormal(positions[t.x], positions[t.y], positions[t.z]);
      const float off = i % 8 == 0 ? 0.0f : std::pow(10.0f, -1.0f - 6.0f * unit(random));
      p = (1.0f - u - v) * positions[t.x] + u * positions[t.y] + v * positions[t.z] + off * n + 0.05f * off * point();
      ++onPlanes;
    }
    const float expected = measured(p);
    const SurfaceHit hit = scene.closestPoint(p);
    REQUIRE(hit.valid);
    CHECK(hit.distance == expected);
    CHECK(scene.closestUnlessCloserThan(p, 0.0f, std::numeric_limits<float>::infinity()).distance == expected);
    CHECK(scene.anyCloserThan(p, TriangleScene::radiusReaching(expected)));
  }
  CHECK(onPlanes == 2000);
}

namespace {

// A unit grid of n x n squares in the plane z = 0, each split along a diagonal, with its faces in
// the order `order` (a permutation), so that the same ties meet Embree's hierarchy in different
// orders.
struct Grid {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
};

Grid shuffledGrid(int n, std::mt19937& random) {
  Grid grid;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) grid.positions.emplace_back(float(i), float(j), 0.0f);
  const auto at = [n](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      grid.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      grid.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  std::shuffle(grid.triangles.begin(), grid.triangles.end(), random);
  return grid;
}

// The lowest index of the faces that hold vertex v.
std::uint32_t lowestFaceAround(const Grid& grid, std::uint32_t v) {
  for (std::uint32_t f = 0; f < grid.triangles.size(); ++f) {
    const glm::uvec3 t = grid.triangles[f];
    if (t.x == v || t.y == v || t.z == v) return f;
  }
  return ~0u;
}

}  // namespace

// A point above a grid vertex is equally far from every face around that vertex, and a ray through
// the vertex hits them all at the same t. Which face Embree hands over first depends on its
// hierarchy, and so on the instruction set it runs with; the answer must not.
TEST_CASE("closest points and ray hits shared by several faces go to the lowest face index", "[geometry][scene]") {
  std::mt19937 random(3);
  constexpr int kSquares = 12;
  int queries = 0;
  for (int shuffle = 0; shuffle < 8; ++shuffle) {
    const Grid grid = shuffledGrid(kSquares, random);
    const TriangleScene scene(grid.positions, grid.triangles);
    for (int j = 1; j < kSquares; ++j)
      for (int i = 1; i < kSquares; ++i) {
        const auto v = std::uint32_t(j * (kSquares + 1) + i);
        const std::uint32_t expected = lowestFaceAround(grid, v);
        const glm::vec3 above(float(i), float(j), 0.75f);
        const SurfaceHit closest = scene.closestPoint(above);
        REQUIRE(closest.valid);
        CHECK(closest.distance == 0.75f);
        CHECK(closest.face == expected);
        CHECK(scene.nearestFootInside(above, 2.0f).face == expected);
        const RayHit hit = scene.intersect(above, glm::vec3(0.0f, 0.0f, -2.0f), 0.0f, 1.0f);
        REQUIRE(hit.valid);
        CHECK(hit.t == 0.375f);
        CHECK(hit.face == expected);
        ++queries;
      }
  }
  CHECK(queries == 8 * 11 * 11);
}

// Away from ties, a ray's hit is the exact-order test's on Embree's face: the same bits on every
// machine, where Embree's own distance and barycentrics round by its instruction set.
TEST_CASE("a ray's hit carries the double-precision test's distance and barycentrics", "[geometry][scene]") {
  const Mesh torus = test::torus(16, 24);
  const TriangleScene scene(torus.positions, torus.triangles);
  std::mt19937 random(13);
  std::uniform_real_distribution<float> where(-2.0f, 2.0f);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 origin(where(random), where(random), 2.0f);
    const glm::vec3 direction(0.3f * where(random), 0.3f * where(random), -1.0f);
    const RayHit hit = scene.intersect(origin, direction, 0.0f, 10.0f);
    if (!hit.valid) continue;
    ++hits;
    const glm::uvec3 t = torus.triangles[hit.face];
    const auto exact = rayTriangleHit(glm::dvec3(origin), glm::dvec3(direction), glm::dvec3(torus.positions[t.x]),
                                      glm::dvec3(torus.positions[t.y]), glm::dvec3(torus.positions[t.z]));
    REQUIRE(exact.has_value());
    CHECK(hit.t == float(exact->t));
    CHECK(hit.bary.y == float(exact->u));
    CHECK(hit.bary.z == float(exact->v));
    // No face is hit before it, by the same test.
    for (const glm::uvec3& s : torus.triangles) {
      const auto other = rayTriangleHit(glm::dvec3(origin), glm::dvec3(direction), glm::dvec3(torus.positions[s.x]),
                                        glm::dvec3(torus.positions[s.y]), glm::dvec3(torus.positions[s.z]));
      if (other && other->t > 0.0) CHECK(float(other->t) >= hit.t);
    }
  }
  CHECK(hits > 300);
}
