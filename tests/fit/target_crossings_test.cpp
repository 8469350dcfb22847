// Where the target crosses itself: two overlapping spheres as one target cross along a circle, and
// the faces asked about are told apart by whether they lie near it.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <vector>

#include "primitives/primitives.h"
#include "surface/target_crossings.h"

using namespace sdm;

TEST_CASE("faces near where the target crosses itself are told from faces away from it", "[fit]") {
  const Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L3"));
  // Spheres of radius 1 at x = 0 and x = 1.5: they cross along the circle x = 0.75.
  std::vector<glm::vec3> positions = sphere.positions;
  std::vector<glm::uvec3> triangles = sphere.triangles;
  const auto offset = std::uint32_t(positions.size());
  for (const glm::vec3& p : sphere.positions) positions.push_back(p + glm::vec3(1.5f, 0.0f, 0.0f));
  for (const glm::uvec3& t : sphere.triangles) triangles.push_back(t + glm::uvec3(offset));
  const TargetSurface target(positions, triangles, nullptr, 0, 1);
  const TargetSurface alone(sphere.positions, sphere.triangles, nullptr, 0, 1);

  // Faces of the first sphere: at the circle, and on the far side.
  std::vector<std::uint32_t> atCircle, farSide;
  for (std::uint32_t f = 0; f < sphere.triangles.size(); ++f) {
    const glm::uvec3 t = sphere.triangles[f];
    const float x = (positions[t.x].x + positions[t.y].x + positions[t.z].x) / 3.0f;
    if (glm::abs(x - 0.75f) < 0.05f) atCircle.push_back(f);
    if (x < -0.9f) farSide.push_back(f);
  }
  REQUIRE(!atCircle.empty());
  REQUIRE(!farSide.empty());

  const TargetCrossings near = crossingsNear(target, positions, triangles, atCircle);
  CHECK(near.pairs > 0);
  CHECK(near.facesThere == atCircle.size());
  const TargetCrossings far = crossingsNear(target, positions, triangles, farSide);
  CHECK(far.pairs == near.pairs);
  CHECK(far.facesThere == 0);
  // One sphere alone does not cross itself: no pair, and no face lies where it would.
  const TargetCrossings none = crossingsNear(alone, sphere.positions, sphere.triangles, atCircle);
  CHECK(none.pairs == 0);
  CHECK(none.facesThere == 0);
}
