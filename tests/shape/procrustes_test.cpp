// Procrustes: the best fit recovers a known motion, and rotated, moved (and scaled) copies of one
// shape average back to that shape in the first copy's frame.
#include "shape/procrustes.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "shape/shape_test_helpers.h"

using namespace sdm;
using namespace sdm::test;

namespace {

std::vector<glm::dvec3> toDouble(const std::vector<glm::vec3>& points) {
  return {points.begin(), points.end()};
}

std::vector<glm::vec3> scaledAbout(const std::vector<glm::vec3>& points, float scale) {
  std::vector<glm::vec3> out;
  for (const glm::vec3& p : points) out.push_back(p * scale);
  return out;
}

}  // namespace

TEST_CASE("the best fit recovers a rotation, a translation and a scale", "[shape][procrustes]") {
  const std::vector<glm::vec3> shape = sphereL2().positions;
  const glm::dmat3 r = rotation({1, 2, 3}, 70.0);
  const glm::dvec3 t(0.5, -2.0, 3.0);
  const std::vector<glm::vec3> target = moved(scaledAbout(shape, 1.5f), r, t);

  const SimilarityTransform rigid = bestFit(toDouble(shape), toDouble(target), Alignment::Similarity);
  CHECK(rigid.scale == Approx(1.5).epsilon(1e-6));
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) CHECK(rigid.rotation[c][row] == Approx(r[c][row]).margin(1e-6));
  CHECK(glm::distance(rigid.translation, t) < 1e-5);

  const SimilarityTransform none = bestFit(toDouble(shape), toDouble(target), Alignment::None);
  CHECK(none.scale == 1.0);
  CHECK(none.translation == glm::dvec3(0.0));
}

TEST_CASE("the best rigid fit never mirrors", "[shape][procrustes]") {
  const std::vector<glm::vec3> shape = sphereL2().positions;
  std::vector<glm::vec3> mirrored = shape;
  for (glm::vec3& p : mirrored) p.x = -p.x;
  const SimilarityTransform t = bestFit(toDouble(shape), toDouble(mirrored), Alignment::Rigid);
  CHECK(glm::determinant(t.rotation) == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("moved copies of one shape align back onto it", "[shape][procrustes]") {
  const Mesh sphere = sphereL2();
  const std::vector<glm::vec3> shape = displaced(sphere.positions, bumpField(sphere.positions), 1.0f);
  const std::vector<std::vector<glm::vec3>> copies{shape, moved(shape, rotation({0, 0, 1}, 40.0), {1, 2, 3}),
                                                   moved(shape, rotation({1, 1, 0}, -120.0), {-4, 0, 0.5}),
                                                   moved(shape, rotation({0.3, -1, 0.2}, 175.0), {0, 0, -2})};
  const std::vector<std::span<const glm::vec3>> spans(copies.begin(), copies.end());

  SECTION("rigid") {
    const ProcrustesResult result = alignShapes(spans, Alignment::Rigid);
    std::vector<glm::vec3> mean(result.mean.begin(), result.mean.end());
    CHECK(maxDistance(mean, shape) < 1e-5);
    CHECK(result.iterations <= 3);
    for (const auto& aligned : result.aligned)
      CHECK(maxDistance({aligned.begin(), aligned.end()}, shape) < 1e-5);
  }
  SECTION("similarity, with scaled copies") {
    std::vector<std::vector<glm::vec3>> scaled = copies;
    scaled[1] = scaledAbout(scaled[1], 2.0f);
    scaled[3] = scaledAbout(scaled[3], 0.5f);
    const std::vector<std::span<const glm::vec3>> scaledSpans(scaled.begin(), scaled.end());
    const ProcrustesResult result = alignShapes(scaledSpans, Alignment::Similarity);
    // The mean has the inputs' mean size: (1 + 2 + 1 + 0.5) / 4 of the shape's, in its frame.
    std::vector<glm::vec3> mean(result.mean.begin(), result.mean.end());
    const std::vector<glm::dvec3> shapeD = toDouble(shape);
    const SimilarityTransform toShape = bestFit(result.mean, shapeD, Alignment::Similarity);
    CHECK(toShape.scale == Approx(4.0 / 4.5).epsilon(1e-5));
    // ... about the first shape's centroid (the rigid fit onto it matches centroids).
    glm::dvec3 centroid(0.0);
    for (const glm::vec3& p : shape) centroid += glm::dvec3(p) / double(shape.size());
    std::vector<glm::vec3> expected;
    for (const glm::vec3& p : shape)
      expected.push_back(glm::vec3(centroid + (glm::dvec3(p) - centroid) * (4.5 / 4.0)));
    CHECK(maxDistance(mean, expected) < 1e-5);
  }
  SECTION("none leaves the inputs where they are") {
    const ProcrustesResult result = alignShapes(spans, Alignment::None);
    CHECK(result.iterations == 0);
    CHECK(maxDistance({result.aligned[2].begin(), result.aligned[2].end()}, copies[2]) == 0.0);
  }
}
