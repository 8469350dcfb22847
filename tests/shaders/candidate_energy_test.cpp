// candidate_energy.comp against its CPU twin (CpuBackend::candidateEnergies): eq. 15 for every
// candidate position of the energy minimization, within 1e-6 relative (bit for bit on lavapipe).
#include <catch2/catch.hpp>

#include <cstring>
#include <numeric>

#include "fit/cpu_backend.h"
#include "io/mesh_io.h"
#include "shaders/shader_test_data.h"
#include "support/test_support.h"
#include "vulkan/validated_backend.h"

using namespace sdm;
using namespace sdm::test;

namespace {

void requireSameEnergies(VulkanBackend& gpu, const TestMesh& m, std::span<const glm::vec3> positions,
                         std::span<const glm::vec3> points, std::span<const std::uint32_t> vertices) {
  const FaceCorrespondences c = correspondFaces(positions, m.mesh.triangles, points, 1e30f);
  const EnergyCandidates candidates = candidatesFor(m, positions, c, vertices, 0.01f);
  REQUIRE(candidates.positions.size() > vertices.size());
  CpuBackend cpu(2);
  cpu.bind(*m.topology, m.mesh.triangles, positions);
  gpu.bind(*m.topology, m.mesh.triangles, positions);
  std::vector<float> expected(candidates.positions.size()), actual(candidates.positions.size(), -1.0f);
  cpu.candidateEnergies(c, candidates, expected);
  gpu.candidateEnergies(c, candidates, actual);
  double worst = 0.0;
  std::size_t differentBits = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    worst = std::max(worst, relativeDifference(expected[i], actual[i]));
    differentBits += std::memcmp(&expected[i], &actual[i], sizeof(float)) != 0;
  }
  CHECK(worst <= 1e-6);
  CHECK(differentBits == 0);
}

std::vector<std::uint32_t> everyVertex(std::size_t n, std::size_t step = 1) {
  std::vector<std::uint32_t> v;
  for (std::size_t i = 0; i < n; i += step) v.push_back(std::uint32_t(i));
  return v;
}

}  // namespace

TEST_CASE("candidate_energy: every vertex of a sphere, points around it", "[shaders][candidate_energy]") {
  const TestMesh sphere = sphereMesh(3);
  Random random(15);
  const auto points = pointsAroundSphere(random, 10000);
  auto gpu = validatedBackend();
  requireSameEnergies(*gpu, sphere, sphere.mesh.positions, points, everyVertex(sphere.mesh.positions.size()));
  requireNoValidationMessages(*gpu);
}

TEST_CASE("candidate_energy: vertices with more points than one pass adds", "[shaders][candidate_energy]") {
  const TestMesh sphere = sphereMesh(2);
  Random random(16);
  const auto points = pointsAroundSphere(random, 8000);  // hundreds of points around each vertex
  KernelTuning tuning;
  tuning.chunk = 13;
  auto gpu = validatedBackend(tuning);
  requireSameEnergies(*gpu, sphere, sphere.mesh.positions, points, everyVertex(sphere.mesh.positions.size(), 3));
  requireNoValidationMessages(*gpu);
}

TEST_CASE("candidate_energy: a sphere template around bunny00", "[shaders][candidate_energy]") {
  const WeldedMesh bunny = weld(readMesh(cgalMesh("bunny00")));
  const TestMesh sphere = sphereMesh(4);
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : bunny.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  std::vector<glm::vec3> placed(sphere.mesh.positions.size());
  for (std::size_t i = 0; i < placed.size(); ++i)
    placed[i] = 0.5f * (lo + hi) + 0.6f * glm::length(hi - lo) * sphere.mesh.positions[i];
  auto gpu = validatedBackend();
  requireSameEnergies(*gpu, sphere, placed, bunny.positions, everyVertex(placed.size(), 2));
  requireNoValidationMessages(*gpu);
}
