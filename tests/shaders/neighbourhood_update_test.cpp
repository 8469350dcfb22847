// neighbourhood_update.comp (and the scatter of the free vertices' moves) against its CPU twin,
// kernels::neighbourhoodMove through CpuBackend: the moved positions and the positions the
// backend keeps afterwards, within 1e-6 relative (bit for bit on lavapipe).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "fit/cpu_backend.h"
#include "geometry/ring_neighbourhood.h"
#include "shaders/shader_test_data.h"
#include "vulkan/validated_backend.h"

using namespace sdm;
using namespace sdm::test;

namespace {

// A batch as runLearningPass builds it: `count` selections with random winners, their ring
// neighbourhoods (which overlap), Gaussian weights, random anchored flags.
NeighbourhoodBatch randomBatch(const TestMesh& m, std::span<const glm::vec3> positions, Random& random, std::size_t count,
                               std::uint32_t rings, double sigma) {
  RingNeighbourhood search(*m.topology);
  std::vector<std::vector<std::pair<std::uint32_t, float>>> reached(positions.size());
  NeighbourhoodBatch batch;
  std::vector<RingMember> members;
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::uint32_t winner = std::uint32_t(random.below(positions.size()));
    batch.winners.push_back(winner);
    batch.targets.push_back(positions[winner] + 0.05f * randomInBox(random));
    search.collect(winner, rings, members);
    for (const RingMember& member : members)
      reached[member.vertex].push_back({k, float(0.4 * std::exp(-0.5 * double(member.ring * member.ring) / (sigma * sigma)))});
  }
  for (std::uint32_t v = 0; v < positions.size(); ++v) {
    if (reached[v].empty()) continue;
    batch.vertices.push_back(v);
    batch.start.push_back(std::uint32_t(batch.selection.size()));
    batch.anchored.push_back(random.uniform() < 0.3 ? 1 : 0);
    for (const auto& [k, g] : reached[v]) batch.selection.push_back(k), batch.weight.push_back(g);
  }
  batch.start.push_back(std::uint32_t(batch.selection.size()));
  batch.alpha = 0.3f;
  return batch;
}

double largestDifference(std::span<const glm::vec3> a, std::span<const glm::vec3> b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) worst = std::max(worst, relativeDifference(a[i][c], b[i][c], 1e-3));
  return worst;
}

std::size_t bitDifferences(std::span<const glm::vec3> a, std::span<const glm::vec3> b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof(glm::vec3)) != 0;
  return n;
}

void requireSameUpdates(VulkanBackend& gpu, const TestMesh& m, std::span<const glm::vec3> start, std::size_t count,
                        std::uint32_t rings, std::uint64_t seed, int batches) {
  CpuBackend cpu(2);
  cpu.bind(*m.topology, m.mesh.triangles, start);
  gpu.bind(*m.topology, m.mesh.triangles, start);
  std::vector<glm::vec3> positions(start.begin(), start.end());
  Random random(seed);
  for (int b = 0; b < batches; ++b) {
    const NeighbourhoodBatch batch = randomBatch(m, positions, random, count, rings, 0.5 * rings + 0.5);
    std::vector<glm::vec3> expected(batch.vertices.size()), actual(batch.vertices.size(), glm::vec3(-7.0f));
    cpu.applyNeighbourhoodUpdates(batch, expected);
    gpu.applyNeighbourhoodUpdates(batch, actual);
    INFO("batch " << b << ": " << batch.vertices.size() << " touched vertices, " << batch.selection.size() << " entries");
    CHECK(largestDifference(expected, actual) <= 1e-6);
    CHECK(bitDifferences(expected, actual) == 0);  // lavapipe computes IEEE floats like the CPU
    // The host moves the anchored vertices (Psi) and tells both backends.
    std::vector<std::uint32_t> anchoredVertices;
    std::vector<glm::vec3> anchoredPositions;
    for (std::size_t i = 0; i < batch.vertices.size(); ++i)
      if (batch.anchored[i]) anchoredVertices.push_back(batch.vertices[i]), anchoredPositions.push_back(0.99f * expected[i]);
    cpu.setPositions(anchoredVertices, anchoredPositions);
    gpu.setPositions(anchoredVertices, anchoredPositions);
    cpu.getPositions(positions);
  }
  std::vector<glm::vec3> kept(positions.size());
  gpu.getPositions(kept);
  CHECK(largestDifference(positions, kept) <= 1e-6);
  CHECK(bitDifferences(positions, kept) == 0);
}

}  // namespace

TEST_CASE("neighbourhood_update: overlapping neighbourhoods on a sphere, batch after batch", "[shaders][neighbourhood_update]") {
  const TestMesh sphere = sphereMesh(4);
  auto gpu = validatedBackend();
  requireSameUpdates(*gpu, sphere, sphere.mesh.positions, 64, 4, 1, 6);
  requireSameUpdates(*gpu, sphere, sphere.mesh.positions, 1, 2, 2, 3);  // the paper's sequential batch of one
  requireNoValidationMessages(*gpu);
}

TEST_CASE("neighbourhood_update: vertices reached by more selections than one pass adds", "[shaders][neighbourhood_update]") {
  // CHUNK = 3: most vertices need several passes, whose partial sums must add up in order.
  const TestMesh sphere = sphereMesh(3);
  KernelTuning tuning;
  tuning.chunk = 3;
  auto gpu = validatedBackend(tuning);
  requireSameUpdates(*gpu, sphere, sphere.mesh.positions, 200, 3, 3, 3);
  requireNoValidationMessages(*gpu);
}

TEST_CASE("neighbourhood_update: staging buffers give the same moves as host-visible ones", "[shaders][neighbourhood_update]") {
  const TestMesh sphere = sphereMesh(3);
  auto gpu = validatedBackend({}, engine::MemoryStrategy::Staging);
  REQUIRE_FALSE(gpu->computeDevice().hostVisibleBuffers());
  requireSameUpdates(*gpu, sphere, sphere.mesh.positions, 32, 3, 4, 4);
  requireNoValidationMessages(*gpu);
}

TEST_CASE("neighbourhood_update: above 65,536 vertices", "[shaders][neighbourhood_update][slow]") {
  const TestMesh sphere = sphereMesh(7);
  auto gpu = validatedBackend();
  requireSameUpdates(*gpu, sphere, sphere.mesh.positions, 2048, 5, 5, 2);
  requireNoValidationMessages(*gpu);
}
