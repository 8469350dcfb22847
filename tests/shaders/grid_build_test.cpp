// The grid_* kernels against PointGrid::build (as the CPU backend calls it): the same layout bit
// for bit, the same cell offsets, and the same points in every cell (their order within a cell
// may differ: the winners do not depend on it).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>

#include "fit/cpu_backend.h"
#include "shaders/shader_test_data.h"
#include "vulkan/validated_backend.h"

using namespace sdm;
using namespace sdm::test;

namespace {

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void requireSameGrid(VulkanBackend& gpu, const TestMesh& m, std::span<const glm::vec3> positions) {
  CpuBackend cpu(1);
  cpu.bind(*m.topology, m.mesh.triangles, positions);
  const PointGrid& expected = cpu.winnerGrid();
  gpu.bind(*m.topology, m.mesh.triangles, positions);
  const VulkanBackend::GridSnapshot actual = gpu.readGrid();

  CHECK(sameBits(actual.layout.originX, expected.origin().x));
  CHECK(sameBits(actual.layout.originY, expected.origin().y));
  CHECK(sameBits(actual.layout.originZ, expected.origin().z));
  CHECK(sameBits(actual.layout.cellSize, expected.cellSize()));
  REQUIRE(actual.layout.dimX == expected.dimensions().x);
  REQUIRE(actual.layout.dimY == expected.dimensions().y);
  REQUIRE(actual.layout.dimZ == expected.dimensions().z);
  REQUIRE(actual.layout.pointCount == positions.size());
  const auto starts = expected.cellStart();
  REQUIRE(actual.cellStart.size() == starts.size());
  std::size_t firstDifference = 0;
  while (firstDifference < starts.size() && starts[firstDifference] == actual.cellStart[firstDifference]) ++firstDifference;
  std::string around;
  for (std::size_t i = firstDifference > 3 ? firstDifference - 3 : 0; i < std::min(starts.size(), firstDifference + 6); ++i)
    around += " [" + std::to_string(i) + "] " + std::to_string(starts[i]) + "/" + std::to_string(actual.cellStart[i]);
  INFO("cell starts differ from entry " << firstDifference << " of " << starts.size() << ":" << around);
  CHECK(firstDifference == starts.size());
  std::vector<std::uint32_t> a = actual.cellPoints, e(expected.cellPoints().begin(), expected.cellPoints().end());
  for (std::size_t c = 0; c + 1 < starts.size(); ++c) {
    std::sort(a.begin() + starts[c], a.begin() + starts[c + 1]);
    std::sort(e.begin() + starts[c], e.begin() + starts[c + 1]);
  }
  CHECK(a == e);
}

}  // namespace

TEST_CASE("grid kernels: the CPU's grid over a sphere and over random points", "[shaders][grid]") {
  auto gpu = validatedBackend();
  const TestMesh sphere = sphereMesh(4);
  requireSameGrid(*gpu, sphere, sphere.mesh.positions);
  Random random(4);
  std::vector<glm::vec3> points(sphere.mesh.positions.size());
  for (glm::vec3& p : points) p = randomInBox(random, 3.0f) * glm::vec3(1.0f, 0.2f, 0.5f);
  requireSameGrid(*gpu, sphere, points);
  requireNoValidationMessages(*gpu);
}

TEST_CASE("grid kernels: a flat point set (one cell thick)", "[shaders][grid]") {
  auto gpu = validatedBackend();
  const TestMesh sphere = sphereMesh(3);
  std::vector<glm::vec3> flat = sphere.mesh.positions;
  for (glm::vec3& p : flat) p.z = 0.0f;
  requireSameGrid(*gpu, sphere, flat);
  requireNoValidationMessages(*gpu);
}

TEST_CASE("grid kernels: the CPU's grid above 65,536 points", "[shaders][grid][slow]") {
  auto gpu = validatedBackend();
  const TestMesh sphere = sphereMesh(7);
  requireSameGrid(*gpu, sphere, sphere.mesh.positions);
  requireNoValidationMessages(*gpu);
}
