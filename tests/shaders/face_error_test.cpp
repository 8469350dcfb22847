// face_error.comp against its CPU twin (CpuBackend::faceErrors, kernels::planeDistance): eq. 3's
// per-face sums of squared plane distances within 1e-6 relative (bit for bit on lavapipe).
#include <catch2/catch.hpp>

#include <cstring>

#include "fit/cpu_backend.h"
#include "io/mesh_io.h"
#include "shaders/shader_test_data.h"
#include "support/test_support.h"
#include "vulkan/validated_backend.h"

using namespace sdm;
using namespace sdm::test;

namespace {

void requireSameFaceErrors(VulkanBackend& gpu, const TestMesh& m, std::span<const glm::vec3> positions,
                           std::span<const glm::vec3> points) {
  const FaceCorrespondences c = correspondFaces(positions, m.mesh.triangles, points, 1e30f);
  REQUIRE(c.points.size() > points.size() / 2);
  CpuBackend cpu(2);
  cpu.bind(*m.topology, m.mesh.triangles, positions);
  gpu.bind(*m.topology, m.mesh.triangles, positions);
  std::vector<float> expected(m.mesh.triangles.size()), actual(m.mesh.triangles.size(), -1.0f);
  cpu.faceErrors(c, expected);
  gpu.faceErrors(c, actual);
  double worst = 0.0;
  std::size_t differentBits = 0;
  for (std::size_t f = 0; f < expected.size(); ++f) {
    worst = std::max(worst, relativeDifference(expected[f], actual[f]));
    differentBits += std::memcmp(&expected[f], &actual[f], sizeof(float)) != 0;
  }
  CHECK(worst <= 1e-6);
  CHECK(differentBits == 0);
}

}  // namespace

TEST_CASE("face_error: points around a sphere", "[shaders][face_error]") {
  const TestMesh sphere = sphereMesh(3);
  Random random(12);
  const auto points = pointsAroundSphere(random, 20000);
  auto gpu = validatedBackend();
  requireSameFaceErrors(*gpu, sphere, sphere.mesh.positions, points);
  // Degenerate faces (no area: the distance to a vertex) take the other branch of planeDistance.
  std::vector<glm::vec3> collapsed = sphere.mesh.positions;
  for (std::size_t i = 0; i < collapsed.size(); i += 5) collapsed[i] = collapsed[sphere.mesh.triangles[0].x];
  requireSameFaceErrors(*gpu, sphere, collapsed, points);
  requireNoValidationMessages(*gpu);
}

TEST_CASE("face_error: faces with more points than one pass adds", "[shaders][face_error]") {
  const TestMesh sphere = sphereMesh(2);
  Random random(13);
  const auto points = pointsAroundSphere(random, 20000);  // about 60 points per face
  KernelTuning tuning;
  tuning.chunk = 7;
  auto gpu = validatedBackend(tuning);
  requireSameFaceErrors(*gpu, sphere, sphere.mesh.positions, points);
  requireNoValidationMessages(*gpu);
}

TEST_CASE("face_error: bunny00's vertices against the bunny itself", "[shaders][face_error]") {
  const TestMesh bunny = weldedWithTopology(readMesh(cgalMesh("bunny00")));
  Random random(14);
  std::vector<glm::vec3> points = bunny.mesh.positions;
  for (glm::vec3& p : points) p += 1e-3f * randomInBox(random);
  auto gpu = validatedBackend();
  requireSameFaceErrors(*gpu, bunny, bunny.mesh.positions, points);
  requireNoValidationMessages(*gpu);
}
