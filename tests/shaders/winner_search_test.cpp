// winner_search.comp against its CPU twin (CpuBackend::findWinners, PointGrid::nearest): the
// winners must be identical - same grid, same float arithmetic, same tie rule - on lavapipe,
// which computes as the CPU does. On another driver (a GPU may fuse a multiply and an add) a
// different winner is accepted only at a near tie: its distance to the query within 1e-5
// relative of the CPU winner's, or the signed-distance rule decided within 1e-5 of its bound.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <span>

#include "fit/cpu_backend.h"
#include "fit/fit_kernels.h"
#include "io/mesh_io.h"
#include "shaders/shader_test_data.h"
#include "support/test_support.h"
#include "vulkan/validated_backend.h"

using namespace sdm;
using namespace sdm::test;

namespace {

std::vector<std::int32_t> cpuWinners(const TestMesh& m, std::span<const glm::vec3> positions,
                                     std::span<const WinnerQuery> queries, float zeta) {
  CpuBackend cpu(2);
  cpu.bind(*m.topology, m.mesh.triangles, positions);
  std::vector<std::int32_t> winners(queries.size(), 7);
  cpu.findWinners(queries, zeta, winners);
  return winners;
}

std::vector<std::int32_t> vulkanWinners(VulkanBackend& gpu, const TestMesh& m, std::span<const glm::vec3> positions,
                                        std::span<const WinnerQuery> queries, float zeta) {
  gpu.bind(*m.topology, m.mesh.triangles, positions);
  std::vector<std::int32_t> winners(queries.size(), 7);
  gpu.findWinners(queries, zeta, winners);
  return winners;
}

// A driver known to compute as the CPU does: winners must match exactly there.
bool computesAsCpu(VulkanBackend& gpu) { return gpu.computeDevice().info().driverName == "llvmpipe"; }

// Winners that differ from the CPU's, not counting near ties on a driver other than lavapipe.
std::size_t mismatches(const std::vector<std::int32_t>& expected, const std::vector<std::int32_t>& actual,
                       std::span<const glm::vec3> positions, std::span<const WinnerQuery> queries, float zeta,
                       VulkanBackend& gpu) {
  constexpr double kTieTolerance = 1e-5;  // relative: a few float roundings of the distances
  const bool exact = computesAsCpu(gpu);
  auto nearBound = [&](std::int32_t w, const WinnerQuery& q) {
    const double sd = kernels::signedDistance(positions[std::size_t(w)], q.point, q.normal);
    return std::isfinite(zeta) && std::fabs(sd + zeta) <= kTieTolerance * (1.0 + std::fabs(sd) + std::fabs(zeta));
  };
  std::size_t n = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (expected[i] == actual[i]) continue;
    if (exact) {
      ++n;
      continue;
    }
    const WinnerQuery& q = queries[i];
    bool tie = false;
    if (expected[i] >= 0 && actual[i] >= 0) {
      const double de = glm::length(positions[std::size_t(expected[i])] - q.point);
      const double da = glm::length(positions[std::size_t(actual[i])] - q.point);
      tie = relativeDifference(de, da) <= kTieTolerance || nearBound(expected[i], q) || nearBound(actual[i], q);
    } else {
      tie = nearBound(expected[i] >= 0 ? expected[i] : actual[i], q);
    }
    n += !tie;
  }
  return n;
}

}  // namespace

TEST_CASE("winner_search: identical winners on a sphere with random queries", "[shaders][winner_search]") {
  const TestMesh sphere = sphereMesh(3);
  Random random(11);
  const auto queries = randomQueries(random, 3000);
  auto gpu = validatedBackend();
  // Mesa's CPU driver is the one held to exact winners (CI's device).
  if (gpu->computeDevice().info().type == VK_PHYSICAL_DEVICE_TYPE_CPU) CHECK(computesAsCpu(*gpu));
  for (const float zeta : {0.0f, 0.05f, std::numeric_limits<float>::infinity()}) {
    INFO("zeta " << zeta);
    const auto expected = cpuWinners(sphere, sphere.mesh.positions, queries, zeta);
    const auto actual = vulkanWinners(*gpu, sphere, sphere.mesh.positions, queries, zeta);
    CHECK(mismatches(expected, actual, sphere.mesh.positions, queries, zeta, *gpu) == 0);
    if (zeta == 0.0f) CHECK(std::count(expected.begin(), expected.end(), -1) > 0);  // some queries have no winner
  }
  requireNoValidationMessages(*gpu);
}

TEST_CASE("winner_search: ties go to the smaller index", "[shaders][winner_search]") {
  // Every vertex twice, at the same position: each winner must be the first copy.
  TestMesh sphere = sphereMesh(2);
  const std::size_t n = sphere.mesh.positions.size();
  std::vector<glm::vec3> doubled = sphere.mesh.positions;
  doubled.insert(doubled.end(), sphere.mesh.positions.begin(), sphere.mesh.positions.end());
  TestMesh twice;
  twice.mesh.positions = doubled;
  twice.mesh.triangles = sphere.mesh.triangles;
  for (const glm::uvec3& t : sphere.mesh.triangles) twice.mesh.triangles.push_back(t + glm::uvec3(std::uint32_t(n)));
  twice.topology = std::make_unique<MeshTopology>(doubled.size(), twice.mesh.triangles);

  Random random(5);
  const auto queries = randomQueries(random, 1000);
  auto gpu = validatedBackend();
  const auto expected = cpuWinners(twice, doubled, queries, 0.02f);
  const auto actual = vulkanWinners(*gpu, twice, doubled, queries, 0.02f);
  CHECK(expected == actual);  // copies at one position: the same arithmetic on any driver, so exact
  for (std::int32_t w : actual) CHECK(w < std::int32_t(n));
  requireNoValidationMessages(*gpu);
}

TEST_CASE("winner_search: random points in a box, zeta from none to everything", "[shaders][winner_search]") {
  Random random(3);
  TestMesh cloud = sphereMesh(4);  // only its vertex count and connectivity matter here
  std::vector<glm::vec3> points(cloud.mesh.positions.size());
  for (glm::vec3& p : points) p = randomInBox(random, 0.5f);
  const auto queries = randomQueries(random, 4096, 0.8f);
  auto gpu = validatedBackend();
  for (const float zeta : {-0.1f, 0.0f, 0.3f}) {
    INFO("zeta " << zeta);
    CHECK(mismatches(cpuWinners(cloud, points, queries, zeta), vulkanWinners(*gpu, cloud, points, queries, zeta), points,
                     queries, zeta, *gpu) == 0);
  }
  requireNoValidationMessages(*gpu);
}

TEST_CASE("winner_search: queries past the loop budget resume and find the same winners", "[shaders][winner_search]") {
  // A budget of 64 steps per pass forces far queries through many resumed passes.
  const TestMesh sphere = sphereMesh(3);
  Random random(8);
  const auto queries = randomQueries(random, 500, 3.0f);
  KernelTuning tuning;
  tuning.winnerBudget = 64;
  auto gpu = validatedBackend(tuning);
  const auto expected = cpuWinners(sphere, sphere.mesh.positions, queries, 0.0f);
  const auto actual = vulkanWinners(*gpu, sphere, sphere.mesh.positions, queries, 0.0f);
  CHECK(mismatches(expected, actual, sphere.mesh.positions, queries, 0.0f, *gpu) == 0);
  CHECK(gpu->statistics().winnerResumePasses > 0);
  requireNoValidationMessages(*gpu);
}

TEST_CASE("winner_search: the bunny's control points against a sphere template", "[shaders][winner_search]") {
  const WeldedMesh bunny = weld(readMesh(cgalMesh("bunny00")));
  const TestMesh sphere = sphereMesh(5);
  // Control points and normals from the bunny's vertices, the sphere scaled around it.
  std::vector<glm::vec3> normals(bunny.positions.size(), glm::vec3(0.0f));
  for (const glm::uvec3& t : bunny.triangles) {
    const glm::vec3 n = glm::cross(bunny.positions[t.y] - bunny.positions[t.x], bunny.positions[t.z] - bunny.positions[t.x]);
    normals[t.x] += n, normals[t.y] += n, normals[t.z] += n;
  }
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : bunny.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float radius = 0.8f * glm::length(hi - lo);
  std::vector<glm::vec3> template_(sphere.mesh.positions.size());
  for (std::size_t i = 0; i < template_.size(); ++i) template_[i] = centre + radius * sphere.mesh.positions[i];
  std::vector<WinnerQuery> queries(4096);
  Random random(2);
  for (WinnerQuery& q : queries) {
    const std::size_t i = std::size_t(random.below(bunny.positions.size()));
    q = {bunny.positions[i], glm::normalize(normals[i])};
  }
  auto gpu = validatedBackend();
  const float zeta = 0.01f * glm::length(hi - lo);
  const auto expected = cpuWinners(sphere, template_, queries, zeta);
  const auto actual = vulkanWinners(*gpu, sphere, template_, queries, zeta);
  CHECK(mismatches(expected, actual, template_, queries, zeta, *gpu) == 0);
  // ... and with the template moved onto the bunny's surface (winners close to their queries).
  std::vector<glm::vec3> onSurface(template_.size());
  for (std::size_t i = 0; i < onSurface.size(); ++i) onSurface[i] = bunny.positions[(i * 7919) % bunny.positions.size()];
  CHECK(mismatches(cpuWinners(sphere, onSurface, queries, zeta), vulkanWinners(*gpu, sphere, onSurface, queries, zeta),
                   onSurface, queries, zeta, *gpu) == 0);
  requireNoValidationMessages(*gpu);
}

TEST_CASE("winner_search: identical winners above 65,536 vertices (lavapipe's loop cut-off)", "[shaders][winner_search][slow]") {
  const TestMesh sphere = sphereMesh(7);  // 163,842 vertices
  REQUIRE(sphere.mesh.positions.size() > 65536);
  Random random(21);
  // Far and near queries: inside the sphere (far from every vertex) and around its surface.
  std::vector<WinnerQuery> queries = randomQueries(random, 2048, 1.1f);
  for (std::size_t i = 0; i < 512; ++i) queries.push_back({0.05f * randomInBox(random), randomDirection(random)});
  auto gpu = validatedBackend();
  for (const float zeta : {0.0f, std::numeric_limits<float>::infinity()}) {
    INFO("zeta " << zeta);
    CHECK(mismatches(cpuWinners(sphere, sphere.mesh.positions, queries, zeta),
                     vulkanWinners(*gpu, sphere, sphere.mesh.positions, queries, zeta), sphere.mesh.positions, queries, zeta,
                     *gpu) == 0);
  }
  requireNoValidationMessages(*gpu);
}

TEST_CASE("winner_search: a grid kept across small moves still gives the exact winners", "[shaders][winner_search]") {
  // Between rebuilds the search widens its pruning bounds by the largest move since the grid
  // was built; the winners must stay those of the CPU's fresh grid, batch after batch.
  const TestMesh sphere = sphereMesh(4);
  std::vector<glm::vec3> positions = sphere.mesh.positions;
  CpuBackend cpu(2);
  cpu.bind(*sphere.topology, sphere.mesh.triangles, positions);
  auto gpu = validatedBackend();
  gpu->bind(*sphere.topology, sphere.mesh.triangles, positions);
  Random random(23);
  const int batches = 12;
  std::size_t compared = 0;
  for (int b = 0; b < batches; ++b) {
    // A few hundred vertices move by up to about a cell (the mean edge is about 0.04).
    std::vector<std::uint32_t> moved;
    std::vector<glm::vec3> to;
    for (int k = 0; k < 300; ++k) {
      const std::uint32_t v = std::uint32_t(random.uniform() * double(positions.size() - 1));
      positions[v] += 0.03f * randomInBox(random);
      moved.push_back(v);
      to.push_back(positions[v]);
    }
    cpu.setPositions(moved, to);
    gpu->setPositions(moved, to);
    const auto queries = randomQueries(random, 2000);
    for (const float zeta : {0.0f, 0.02f, std::numeric_limits<float>::infinity()}) {
      std::vector<std::int32_t> expected(queries.size()), actual(queries.size());
      cpu.findWinners(queries, zeta, expected);
      gpu->findWinners(queries, zeta, actual);
      INFO("batch " << b << ", zeta " << zeta);
      CHECK(mismatches(expected, actual, positions, queries, zeta, *gpu) == 0);
      compared += queries.size();
    }
  }
  CHECK(compared == std::size_t(batches) * 3 * 2000);
  // The grid was reused: far fewer rebuilds than searches.
  CHECK(gpu->statistics().gridRebuilds < std::size_t(batches));
  requireNoValidationMessages(*gpu);
}
