// TriangleScene's early-stopping query against its closest-point query: "some face closer than r"
// must say the same as "the closest face within r exists", also for radii at a point's exact distance.
#include <catch2/catch.hpp>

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
