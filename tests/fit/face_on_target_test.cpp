// The flipped/degenerate rule is one rule: the finish's repairs (isFlippedOrDegenerate) and
// `sdm eval` (classifyFaceOrientation) judge each face the same way, also where rounding the
// centroid decides which face of a crease of the target is closest.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <random>

#include "fit/star_mover.h"
#include "surface/face_on_target.h"
#include "surface/face_orientation.h"

using namespace sdm;

namespace {

// A valley along x: two slopes rising from it, outward normals (0, 1, 1) (left, y < 0) and
// (0, -1, 1) (right). The slopes do not share the valley's vertices, so the normal jumps there (as
// it does where a prepared proxy's pieces meet), and above the valley the sign of y decides which
// slope is closest.
TargetSurface valley() {
  std::vector<glm::vec3> positions = {{-2, 0, 0}, {2, 0, 0}, {-2, -2, 2}, {2, -2, 2},
                                      {-2, 0, 0}, {2, 0, 0}, {-2, 2, 2},  {2, 2, 2}};
  std::vector<glm::uvec3> triangles = {{0, 3, 1}, {0, 2, 3}, {4, 5, 7}, {4, 7, 6}};
  return TargetSurface(TargetSurface::Open{}, std::move(positions), std::move(triangles));
}

}  // namespace

TEST_CASE("the finish and sdm eval call the same faces flipped on a crease of the target") {
  const TargetSurface target = valley();
  REQUIRE(target.closest({0.0f, -0.5f, 1.0f}).normal.y > 0.5f);
  REQUIRE(target.closest({0.0f, 0.5f, 1.0f}).normal.y < -0.5f);
  // Upright faces above the valley facing -y: outward against the right slope, flipped against
  // the left one. Their centroids lie within rounding of y = 0, where the float centroid and the
  // double one, rounded to float, are closest to different slopes for some of them.
  std::mt19937 random(7);
  std::uniform_real_distribution<float> along(-1.0f, 1.0f), up(0.3f, 1.0f), across(-1e-7f, 1e-7f);
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
  std::size_t roundingSplits = 0;
  for (std::uint32_t k = 0; k < 4000; ++k) {
    const float x = along(random), z = up(random), y = across(random);
    const glm::vec3 a(x - 0.3f, y, z), b(x + 0.3f, y, z), c(x, y, z + 0.5f);
    const glm::vec3 floatCentroid = (a + b + c) / 3.0f;
    const glm::vec3 doubleCentroid((glm::dvec3(a) + glm::dvec3(b) + glm::dvec3(c)) / 3.0);
    if ((target.closest(floatCentroid).normal.y > 0.0f) != (target.closest(doubleCentroid).normal.y > 0.0f)) ++roundingSplits;
    positions.insert(positions.end(), {a, b, c});
    triangles.push_back({3 * k, 3 * k + 1, 3 * k + 2});
  }
  INFO("rounding splits " << roundingSplits);
  REQUIRE(glm::cross(positions[1] - positions[0], positions[2] - positions[0]).y < 0.0f);
  REQUIRE(roundingSplits > 0);  // the case the rule must get the same both ways is there

  const FaceOrientation judged = classifyFaceOrientation(positions, triangles, target);
  std::vector<std::uint8_t> flippedByEval(triangles.size(), 0);
  for (std::uint32_t f : judged.flipped) flippedByEval[f] = 1;
  std::size_t flipped = 0, disagreements = 0, boundedDisagreements = 0;
  // The finish bounds its search by target faces under the corners: faces of either slope, or both.
  const std::uint32_t cornerFaces[3][3] = {{0, 0, 0}, {3, 3, 2}, {1, 2, 3}};
  for (std::uint32_t f = 0; f < triangles.size(); ++f) {
    const glm::uvec3 t = triangles[f];
    const bool byFinish = isFlippedOrDegenerate(positions[t.x], positions[t.y], positions[t.z], target);
    flipped += byFinish;
    disagreements += byFinish != bool(flippedByEval[f]);
    boundedDisagreements +=
        isFlippedOrDegenerate(positions[t.x], positions[t.y], positions[t.z], target, cornerFaces[f % 3]) != bool(flippedByEval[f]);
  }
  CHECK(boundedDisagreements == 0);
  CHECK(judged.degenerate.empty());
  CHECK(flipped > 0);
  CHECK(flipped < triangles.size());
  CHECK(disagreements == 0);
}
