// TriangleScene's early-stopping query against its closest-point query: "some face closer than r"
// must say the same as "the closest face within r exists", also for radii at a point's exact distance.
#include <catch2/catch.hpp>

#include <random>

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
