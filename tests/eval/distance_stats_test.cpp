// The summaries and the sampler under the distance figures.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <numeric>

#include "eval/distance_stats.h"
#include "geometry/surface_sampling.h"

using namespace sdm;

TEST_CASE("max, nearest-rank 95th percentile and mean", "[eval][stats]") {
  std::vector<float> values(100);
  std::iota(values.begin(), values.end(), 1.0f);
  std::reverse(values.begin(), values.end());
  const DistanceStats s = summarizeDistances(values);
  CHECK(s.max == 100.0);
  CHECK(s.p95 == 95.0);
  CHECK(s.mean == Approx(50.5));
  CHECK(summarizeDistances(std::vector<float>{3.0f}).p95 == 3.0);
  CHECK(summarizeDistances({}).max == 0.0);
  CHECK(fractionWithin(values, 10.0) == Approx(0.1));
  CHECK(fractionWithin({}, 1.0) == 1.0);
}

TEST_CASE("surface samples are on the mesh, uniform by area and reproducible", "[eval][sampling]") {
  // Two triangles of areas 0.5 and 1.5 in the plane z = 0.
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {3, 0, 0}, {4, 0, 0}, {3, 3, 0}};
  const std::vector<glm::uvec3> t = {{0, 1, 2}, {3, 4, 5}};
  const std::vector<glm::vec3> samples = sampleSurface(p, t, 20000, 5);
  REQUIRE(samples.size() == 20000);
  std::size_t inFirst = 0;
  for (const glm::vec3& s : samples) {
    CHECK(s.z == 0.0f);
    if (s.x <= 1.0f) {
      ++inFirst;
      CHECK(s.x + s.y <= 1.0f + 1e-6f);
    } else {
      CHECK(s.x >= 3.0f - 1e-6f);
      CHECK(s.y <= 3.0f * (4.0f - s.x) + 1e-5f);  // below the edge (4, 0)-(3, 3)
    }
  }
  CHECK(double(inFirst) / 20000.0 == Approx(0.25).margin(0.015));
  CHECK(sampleSurface(p, t, 100, 5) == std::vector<glm::vec3>(samples.begin(), samples.begin() + 100));
  CHECK(sampleSurface(p, t, 100, 6) != std::vector<glm::vec3>(samples.begin(), samples.begin() + 100));
}
