// PointGrid on inputs that used to make it loop or convert garbage: NaN and infinite cell sizes,
// non-finite points, boxes beyond float, queries far outside the grid. Every answer is checked
// against a search over all the points.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "geometry/point_grid.h"

using namespace sdm;

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::vector<glm::vec3> randomPoints(std::size_t count, float scale, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> coordinate(-scale, scale);
  std::vector<glm::vec3> points(count);
  for (glm::vec3& p : points) p = {coordinate(random), coordinate(random), coordinate(random)};
  return points;
}

// The nearest point by the grid's rule (squared distance, ties to the smaller index: also when
// every squared distance overflows to infinity), by looking at all.
std::int32_t bruteNearest(const std::vector<glm::vec3>& points, const glm::vec3& query) {
  std::int32_t best = -1;
  float bestDistance = kInfinity;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float d = PointGrid::squaredDistance(points[i], query);
    if (best < 0 || d < bestDistance) bestDistance = d, best = std::int32_t(i);
  }
  return best;
}

const auto acceptAll = [](std::uint32_t) { return true; };

void requireExactNearest(const PointGrid& grid, const std::vector<glm::vec3>& points, const std::vector<glm::vec3>& queries) {
  for (const glm::vec3& q : queries) {
    INFO("query " << q.x << " " << q.y << " " << q.z);
    CHECK(grid.nearest(q, acceptAll) == bruteNearest(points, q));
  }
}

}  // namespace

TEST_CASE("a NaN cell size, a non-finite point or a box beyond float is refused, not looped on", "[geometry][grid]") {
  std::vector<glm::vec3> points = randomPoints(50, 1.0f, 1);
  PointGrid grid;
  CHECK_THROWS_AS(grid.build(points, kNaN), std::invalid_argument);
  points[17].y = kNaN;
  CHECK_THROWS_AS(grid.build(points, 0.1f), std::invalid_argument);
  points[17].y = kInfinity;
  CHECK_THROWS_AS(grid.build(points, 0.1f), std::invalid_argument);
  points[17].y = 3e38f;
  points[18].y = -3e38f;  // both finite, their difference is not
  CHECK_THROWS_AS(grid.build(points, 0.1f), std::invalid_argument);
}

TEST_CASE("huge coordinates and an infinite cell size give one exact grid", "[geometry][grid]") {
  // A cell rule that squares a box of 1e20 overflows to +infinity: the grid is one cell.
  const std::vector<glm::vec3> points = randomPoints(300, 1e20f, 2);
  PointGrid grid;
  grid.build(points, kInfinity);
  CHECK(grid.dimensions() == glm::ivec3(1));
  CHECK(std::isfinite(grid.cellSize()));
  requireExactNearest(grid, points, randomPoints(50, 2e20f, 3));
}

TEST_CASE("cell sizes far too small stay within the cell budget and exact", "[geometry][grid]") {
  const std::vector<glm::vec3> points = randomPoints(400, 1.0f, 4);
  for (float size : {0.0f, -1.0f, 1e-30f, std::numeric_limits<float>::denorm_min()}) {
    INFO("cell size " << size);
    PointGrid grid;
    grid.build(points, size, std::size_t(1) << 12);
    const glm::ivec3 d = grid.dimensions();
    CHECK(std::size_t(d.x) * d.y * d.z <= (std::size_t(1) << 12));
    CHECK(grid.cellSize() > 0.0f);
    requireExactNearest(grid, points, randomPoints(30, 1.5f, 5));
  }
  // Points a denormal apart: the smallest cell size is still a normal float.
  const std::vector<glm::vec3> tiny = {glm::vec3(0.0f), glm::vec3(1e-40f, 0.0f, 0.0f)};
  PointGrid grid;
  grid.build(tiny, 0.0f);
  CHECK(grid.cellSize() >= std::numeric_limits<float>::min());
  CHECK(grid.dimensions() == glm::ivec3(1));
}

TEST_CASE("queries far outside the grid, or not finite, are answered", "[geometry][grid]") {
  const std::vector<glm::vec3> points = randomPoints(500, 1.0f, 6);
  PointGrid grid;
  grid.build(points, 0.05f);
  // Cell coordinates beyond any int: the grid clamps them instead of converting garbage.
  requireExactNearest(grid, points, {{1e30f, 0.0f, 0.0f}, {-1e30f, 2e29f, -3e29f}, {0.0f, 0.0f, 3e38f}, {5.0f, -7.0f, 1e12f}});
  CHECK(grid.nearest({kNaN, 0.0f, 0.0f}, acceptAll) == -1);
  CHECK(grid.nearest({0.0f, kInfinity, 0.0f}, acceptAll) == -1);
  CHECK(grid.nearest({0.0f, 0.0f, -kInfinity}, acceptAll) == -1);

  std::size_t visited = 0;
  auto count = [&](std::uint32_t, float) { ++visited; };
  grid.forEachWithin({kNaN, 0.0f, 0.0f}, 1.0f, count);
  grid.forEachWithin(glm::vec3(0.0f), kNaN, count);
  CHECK(visited == 0);
  grid.forEachWithin({1e30f, 0.0f, 0.0f}, 1.0f, count);
  CHECK(visited == 0);
  grid.forEachWithin(glm::vec3(0.0f), kInfinity, count);
  CHECK(visited == points.size());
}
