// FaceBoxGrid against a search over all faces: every face whose box meets a query box is visited,
// for faces of mixed sizes, slivers that span the grid, query boxes outside it and corners that
// are not finite.
#include <catch2/catch.hpp>

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <vector>

#include "geometry/face_box_grid.h"

using namespace sdm;

namespace {

struct Soup {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
};

// Small triangles scattered in a unit cube, every tenth one ten times larger.
Soup randomSoup(std::size_t count, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), offset(-0.02f, 0.02f);
  Soup soup;
  for (std::size_t f = 0; f < count; ++f) {
    const glm::vec3 centre(unit(random), unit(random), unit(random));
    const float scale = f % 10 == 0 ? 10.0f : 1.0f;
    const std::uint32_t first = std::uint32_t(soup.positions.size());
    for (int k = 0; k < 3; ++k) soup.positions.push_back(centre + scale * glm::vec3(offset(random), offset(random), offset(random)));
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  return soup;
}

bool boxesMeet(const Soup& soup, std::uint32_t f, const glm::vec3& low, const glm::vec3& high) {
  const glm::uvec3 t = soup.triangles[f];
  const glm::vec3 a = soup.positions[t.x], b = soup.positions[t.y], c = soup.positions[t.z];
  const glm::vec3 faceLow = glm::min(a, glm::min(b, c)), faceHigh = glm::max(a, glm::max(b, c));
  return glm::all(glm::lessThanEqual(faceLow, high)) && glm::all(glm::lessThanEqual(low, faceHigh));
}

// The faces the grid visits, and a check that every face whose box meets the query is among them.
std::set<std::uint32_t> requireAllMeetingVisited(const FaceBoxGrid& grid, const Soup& soup, const glm::vec3& low,
                                                 const glm::vec3& high) {
  std::set<std::uint32_t> visited;
  grid.forEachFaceMeeting(low, high, [&](std::uint32_t f) { visited.insert(f); });
  for (std::uint32_t f = 0; f < soup.triangles.size(); ++f)
    if (boxesMeet(soup, f, low, high)) {
      INFO("face " << f);
      CHECK(visited.count(f) == 1);
    }
  return visited;
}

}  // namespace

TEST_CASE("the face grid visits every face whose box meets the query box", "[geometry][grid]") {
  const Soup soup = randomSoup(2000, 7);
  FaceBoxGrid grid;
  grid.build(soup.positions, soup.triangles, 1.0f, 64);
  std::mt19937 random(11);
  std::uniform_real_distribution<float> where(-0.2f, 1.2f), size(0.0f, 0.1f);
  std::size_t visitedTotal = 0, meetingTotal = 0;
  for (int q = 0; q < 300; ++q) {
    const glm::vec3 low(where(random), where(random), where(random));
    const glm::vec3 high = low + glm::vec3(size(random), size(random), size(random));
    visitedTotal += requireAllMeetingVisited(grid, soup, low, high).size();
    for (std::uint32_t f = 0; f < soup.triangles.size(); ++f) meetingTotal += boxesMeet(soup, f, low, high);
  }
  // The grid is worth having: a query visits a small share of the faces, not all of them.
  CHECK(meetingTotal > 0);
  CHECK(visitedTotal < 300 * soup.triangles.size() / 10);
}

TEST_CASE("a sliver across the grid and a query outside it are still found", "[geometry][grid]") {
  Soup soup = randomSoup(500, 3);
  const std::uint32_t first = std::uint32_t(soup.positions.size());
  soup.positions.push_back({-1.0f, 0.5f, 0.5f});
  soup.positions.push_back({2.0f, 0.5f, 0.5f});
  soup.positions.push_back({2.0f, 0.5001f, 0.5f});
  soup.triangles.push_back({first, first + 1, first + 2});
  const std::uint32_t sliver = std::uint32_t(soup.triangles.size() - 1);
  FaceBoxGrid grid;
  grid.build(soup.positions, soup.triangles, 1.0f, 8);
  CHECK(requireAllMeetingVisited(grid, soup, {0.3f, 0.49f, 0.49f}, {0.31f, 0.51f, 0.51f}).count(sliver) == 1);
  requireAllMeetingVisited(grid, soup, {5.0f, 5.0f, 5.0f}, {6.0f, 6.0f, 6.0f});
  requireAllMeetingVisited(grid, soup, {-3.0f, -3.0f, -3.0f}, {3.0f, 3.0f, 3.0f});
}

TEST_CASE("faces with a corner that is not finite are left out, and an empty mesh visits nothing", "[geometry][grid]") {
  Soup soup = randomSoup(100, 5);
  soup.positions[soup.triangles[4].y].x = std::numeric_limits<float>::quiet_NaN();
  soup.positions[soup.triangles[9].z].y = std::numeric_limits<float>::infinity();
  FaceBoxGrid grid;
  grid.build(soup.positions, soup.triangles, 1.0f, 64);
  std::set<std::uint32_t> visited;
  grid.forEachFaceMeeting(glm::vec3(-10.0f), glm::vec3(10.0f), [&](std::uint32_t f) { visited.insert(f); });
  CHECK(visited.size() == soup.triangles.size() - 2);
  CHECK(visited.count(4) == 0);
  CHECK(visited.count(9) == 0);

  FaceBoxGrid empty;
  empty.build({}, {}, 1.0f, 64);
  std::size_t calls = 0;
  empty.forEachFaceMeeting(glm::vec3(-1.0f), glm::vec3(1.0f), [&](std::uint32_t) { ++calls; });
  CHECK(calls == 0);
}
