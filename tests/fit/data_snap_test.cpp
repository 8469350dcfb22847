// snapOntoData on a built case: a grid just above a plane of data, with a judge of bad faces that
// the test controls. The snap must move vertices onto the data, move back those whose faces the
// judge would newly count, and mend faces that were bad before when moving them onto the data
// makes them good.
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "fit/data_snap.h"

using namespace sdm;

namespace {

struct Grid {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
};

// n x n vertices over [-1, 1]^2 at height z, faces turned towards +z (or -z where x < flipBelowX).
Grid grid(int n, float z, float flipBelowX = -2.0f) {
  Grid g;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) g.positions.push_back({-1.0f + 2.0f * i / (n - 1), -1.0f + 2.0f * j / (n - 1), z});
  auto at = [n](int i, int j) { return std::uint32_t(j * n + i); };
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      glm::uvec3 a{at(i, j), at(i + 1, j), at(i + 1, j + 1)}, b{at(i, j), at(i + 1, j + 1), at(i, j + 1)};
      if (g.positions[a.x].x + 1.0f / (n - 1) < flipBelowX) std::swap(a.y, a.z), std::swap(b.y, b.z);
      g.triangles.push_back(a), g.triangles.push_back(b);
    }
  return g;
}


// A judge that calls bad the faces of `mesh` for which `bad(face corners)` holds.
template <typename Rule>
BadFaces judgeBy(const Grid& mesh, Rule bad) {
  return [&mesh, bad](std::span<const glm::vec3> at) {
    std::vector<std::uint32_t> list;
    for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
      const glm::uvec3 t = mesh.triangles[f];
      if (bad(at[t.x], at[t.y], at[t.z])) list.push_back(f);
    }
    return list;
  };
}

}  // namespace

TEST_CASE("the snap onto the data adds no face its judge counts as bad") {
  const Grid data = grid(9, 0.0f), proxyGrid = grid(9, 0.1f);
  const TargetSurface dataSurface(TargetSurface::Open{}, data.positions, data.triangles);
  const TargetSurface proxy(TargetSurface::Open{}, proxyGrid.positions, proxyGrid.triangles);
  Grid mesh = grid(13, 0.1f);
  // The judge: a face right of x = 0.5 is bad once it sits on the data (below z = 0.05).
  const BadFaces judge = judgeBy(mesh, [](const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    return (a.x + b.x + c.x) / 3.0f > 0.5f && (a.z + b.z + c.z) / 3.0f < 0.05f;
  });
  const SnapResult snap = snapOntoData(mesh.positions, mesh.triangles, proxy, dataSurface, 0.2f, {}, judge);
  CHECK(judge(mesh.positions).empty());
  CHECK_FALSE(snap.undone);
  CHECK(snap.reverted > 0);
  std::size_t onData = 0, leftOfJudged = 0;
  for (const glm::vec3& p : mesh.positions) {
    if (p.x < 0.3f) {
      ++leftOfJudged;
      onData += p.z == 0.0f;
    }
  }
  CHECK(onData == leftOfJudged);  // where the judge has nothing against it, every vertex moved
  CHECK(snap.moved >= onData);
}

TEST_CASE("the snap mends a face bad before it when the data under it faces away from the proxy") {
  // Left of x = -0.5 the data's triangles face -z: the first moves skip it (its normal disagrees
  // with the proxy's), and the judge calls a face there bad while it is off the data.
  const Grid data = grid(9, 0.0f, -0.5f), proxyGrid = grid(9, 0.1f);
  const TargetSurface dataSurface(TargetSurface::Open{}, data.positions, data.triangles);
  const TargetSurface proxy(TargetSurface::Open{}, proxyGrid.positions, proxyGrid.triangles);
  Grid mesh = grid(13, 0.1f);
  const BadFaces judge = judgeBy(mesh, [](const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    return (a.x + b.x + c.x) / 3.0f < -0.8f && std::max({a.z, b.z, c.z}) > 0.05f;
  });
  const std::size_t badBefore = judge(mesh.positions).size();
  REQUIRE(badBefore > 0);
  const SnapResult snap = snapOntoData(mesh.positions, mesh.triangles, proxy, dataSurface, 0.2f, {}, judge);
  const std::size_t badAfter = judge(mesh.positions).size();
  CHECK(badAfter < badBefore);
  CHECK(snap.mended == badBefore - badAfter);
}
