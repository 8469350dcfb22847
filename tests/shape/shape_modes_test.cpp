// The mean and the principal modes of shapes with a known mean and a known variation:
// base + t_i * d has mean base + mean(t) * d and one mode, along d.
#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <numeric>

#include "shape/shape_average.h"
#include "shape/shape_test_helpers.h"

using namespace sdm;
using namespace sdm::test;

namespace {

double dot(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  double sum = 0.0;
  for (std::size_t v = 0; v < a.size(); ++v) sum += glm::dot(a[v], b[v]);
  return sum;
}

ShapeAverage averageOf(const std::vector<std::vector<glm::vec3>>& shapes, Alignment alignment,
                       std::size_t modes) {
  const std::vector<std::span<const glm::vec3>> spans(shapes.begin(), shapes.end());
  return averageShapes(spans, {alignment, modes});
}

// Two independent fields, so that the shapes vary in more than one direction.
std::vector<std::vector<glm::vec3>> twoFieldShapes(const std::vector<glm::vec3>& base) {
  const std::vector<glm::vec3> d = bumpField(base);
  std::vector<glm::vec3> e;
  for (const glm::vec3& p : base) e.push_back({0.0f, 0.1f * p.z * p.z, -0.2f * p.y});
  std::vector<std::vector<glm::vec3>> shapes;
  const float t[] = {-1.0f, 0.5f, 2.0f, 0.0f, 1.5f};
  const float s[] = {0.3f, -0.2f, 0.1f, 0.6f, -0.5f};
  for (int i = 0; i < 5; ++i) shapes.push_back(displaced(displaced(base, d, t[i]), e, s[i]));
  return shapes;
}

}  // namespace

TEST_CASE("the mean of base + t_i * d is base + mean(t) * d, and the first mode is d", "[shape][modes]") {
  const std::vector<glm::vec3> base = sphereL2().positions;
  const std::vector<glm::vec3> d = bumpField(base);
  const std::vector<float> t{-1.0f, 0.25f, 2.0f, 0.75f};
  std::vector<std::vector<glm::vec3>> shapes;
  for (float ti : t) shapes.push_back(displaced(base, d, ti));
  const float meanT = std::accumulate(t.begin(), t.end(), 0.0f) / float(t.size());

  const ShapeAverage average = averageOf(shapes, Alignment::None, 2);
  CHECK(maxDistance(average.mean, displaced(base, d, meanT)) < 1e-5);
  REQUIRE(average.modes.modes.size() == 2);
  const ShapeMode& first = average.modes.modes[0];
  std::vector<glm::dvec3> unitD(d.begin(), d.end());
  const double length = std::sqrt(dot(unitD, unitD));
  for (glm::dvec3& v : unitD) v /= length;
  CHECK(std::abs(dot(first.direction, unitD)) == Approx(1.0).epsilon(1e-6));
  CHECK(first.varianceShare == Approx(1.0).epsilon(1e-6));
  // The variance of t (n - 1 in the denominator) times |d|^2.
  double variance = 0.0;
  for (float ti : t) variance += double(ti - meanT) * double(ti - meanT) / double(t.size() - 1);
  CHECK(first.variance == Approx(variance * length * length).epsilon(1e-5));
  // Nothing else varies: the second mode is below the noise floor.
  CHECK(average.modes.modes[1].variance == 0.0);
  CHECK(average.modes.modes[1].varianceShare == 0.0);
}

TEST_CASE("modes are orthonormal, their shares sum to at most 1, and rebuild the inputs", "[shape][modes]") {
  const std::vector<std::vector<glm::vec3>> shapes = twoFieldShapes(sphereL2().positions);
  for (std::size_t count : {std::size_t(2), std::size_t(4)}) {
    SECTION("K = " + std::to_string(count)) {
      const ShapeAverage average = averageOf(shapes, Alignment::None, count);
      const auto& modes = average.modes.modes;
      REQUIRE(modes.size() == count);
      double shares = 0.0;
      for (std::size_t a = 0; a < count; ++a) {
        shares += modes[a].varianceShare;
        if (a > 0) CHECK(modes[a].variance <= modes[a - 1].variance);
        if (modes[a].variance == 0.0) continue;
        for (std::size_t b = 0; b < count; ++b)
          if (modes[b].variance > 0.0)
            CHECK(dot(modes[a].direction, modes[b].direction) == Approx(a == b ? 1.0 : 0.0).margin(1e-9));
      }
      CHECK(shares <= 1.0 + 1e-12);
      if (count == shapes.size() - 1) CHECK(shares == Approx(1.0).epsilon(1e-9));
      // Two fields: two modes hold it all.
      CHECK(modes[0].varianceShare + modes[1].varianceShare == Approx(1.0).epsilon(1e-6));
      for (std::size_t i = 0; i < shapes.size(); ++i) {
        std::vector<glm::vec3> rebuilt = average.mean;
        for (std::size_t k = 0; k < count; ++k)
          for (std::size_t v = 0; v < rebuilt.size(); ++v)
            rebuilt[v] +=
                glm::vec3(average.modes.coefficients[i][k] * modes[k].stdDev() * modes[k].direction[v]);
        CHECK(maxDistance(rebuilt, shapes[i]) < 1e-5);
      }
    }
  }
}

TEST_CASE("the coefficients are in standard deviations: their sample variance is 1", "[shape][modes]") {
  const std::vector<std::vector<glm::vec3>> shapes = twoFieldShapes(sphereL2().positions);
  const ShapeAverage average = averageOf(shapes, Alignment::None, 2);
  for (std::size_t k = 0; k < 2; ++k) {
    double mean = 0.0, square = 0.0;
    for (const auto& c : average.modes.coefficients) mean += c[k], square += c[k] * c[k];
    CHECK(mean == Approx(0.0).margin(1e-9));
    CHECK(square / double(shapes.size() - 1) == Approx(1.0).epsilon(1e-9));
  }
}

TEST_CASE("identical inputs average to themselves, with modes of variance 0", "[shape][modes]") {
  const std::vector<glm::vec3> base = sphereL2().positions;
  const ShapeAverage average = averageOf({base, base, base}, Alignment::None, 2);
  CHECK(average.mean == base);
  CHECK(average.modes.totalVariance == 0.0);
  for (const ShapeMode& mode : average.modes.modes) CHECK(mode.variance == 0.0);
  const ShapeAverage rigid = averageOf({base, base, base}, Alignment::Rigid, 0);
  CHECK(maxDistance(rigid.mean, base) < 1e-6);
}

TEST_CASE("one input is its own mean", "[shape][modes]") {
  const std::vector<glm::vec3> base = sphereL2().positions;
  const ShapeAverage average = averageOf({base}, Alignment::Similarity, 0);
  CHECK(maxDistance(average.mean, base) < 1e-6);
  CHECK_THROWS_AS(averageOf({base}, Alignment::None, 1), std::invalid_argument);
}
