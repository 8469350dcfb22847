// Whole fits on both backends: with the same seed, the Vulkan backend (on lavapipe in CI, with
// the validation layer on) must reach the same quality as the CPU reference - flipped faces,
// self-intersections and coverage equal, distances within 5 % - and repeat itself bit for bit.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "fit/cpu_backend.h"
#include "fit/fit_support.h"
#include "support/test_support.h"
#include "vulkan/validated_backend.h"

using namespace sdm;

namespace {

struct BothBackends {
  test::FitRun cpu, vulkan;
};

BothBackends fitOnBoth(const std::string& templateInput, const std::string& targetInput, FitOptions options = {}) {
  options.seed = 7;
  CpuBackend cpuBackend(2);
  BothBackends runs;
  runs.cpu = test::runFitJob(templateInput, targetInput, options, {}, cpuBackend);
  const auto vulkanBackend = test::validatedBackend();
  runs.vulkan = test::runFitJob(templateInput, targetInput, options, {}, *vulkanBackend);
  test::requireNoValidationMessages(*vulkanBackend);
  return runs;
}

void requireSameQuality(const BothBackends& runs) {
  const QualityReport &c = runs.cpu.quality, &v = runs.vulkan.quality;
  INFO("cpu: " << c.toJson().dump());
  INFO("vulkan: " << v.toJson().dump());
  CHECK(v.flippedFaces == c.flippedFaces);
  CHECK(v.selfIntersectingPairs == c.selfIntersectingPairs);
  CHECK(v.degenerateFaces == c.degenerateFaces);
  CHECK(v.coverage == Approx(c.coverage).margin(1e-9));
  for (auto [a, b] : {std::pair{c.outputToTarget.p95, v.outputToTarget.p95}, {c.outputToTarget.max, v.outputToTarget.max},
                      {c.targetToOutput.p95, v.targetToOutput.p95}, {c.targetToOutput.max, v.targetToOutput.max}})
    CHECK(std::fabs(a - b) <= 0.05 * std::max(a, b) + 1e-7 * c.targetDiagonal);
  CHECK(runs.vulkan.prepared.problem.triangles == runs.cpu.prepared.problem.triangles);
}

}  // namespace

TEST_CASE("vulkan and cpu fits of a sphere onto an ellipsoid reach the same quality", "[vulkan][fit]") {
  const BothBackends runs = fitOnBoth("sphere:L3", "ellipsoid");
  requireSameQuality(runs);
  CHECK(runs.vulkan.quality.flippedFaces == 0);
  CHECK(runs.vulkan.outcome.report["backend"]["name"] == "vulkan");
}

TEST_CASE("vulkan and cpu fits of a sphere onto CGAL's blobby reach the same quality", "[vulkan][fit]") {
  requireSameQuality(fitOnBoth("sphere:L3", test::cgalMesh("blobby").string()));
}

TEST_CASE("vulkan and cpu fits of CGAL's blobby onto a sphere reach the same quality", "[vulkan][fit]") {
  requireSameQuality(fitOnBoth(test::cgalMesh("blobby").string(), "sphere"));
}

TEST_CASE("the paper's method (energy minimization kernels) on both backends", "[vulkan][fit]") {
  FitOptions options;
  options.method = FitMethod::Paper;
  options.eta0 = 2.0;
  const BothBackends runs = fitOnBoth("sphere:L2", "ellipsoid", options);
  requireSameQuality(runs);
  // The energy kernels ran on the device and were timed.
  const auto& kernels = runs.vulkan.outcome.report["backend"]["kernel_seconds"];
  CHECK(kernels.contains("winners"));
  CHECK(kernels.contains("updates"));
  CHECK(kernels.contains("energies"));
  CHECK(kernels.contains("face_errors"));
}

TEST_CASE("a vulkan fit repeats itself bit for bit with the same seed", "[vulkan][fit]") {
  FitOptions options;
  options.seed = 3;
  const auto first = test::validatedBackend();
  const test::FitRun a = test::runFitJob("sphere:L3", test::cgalMesh("blobby").string(), options, {}, *first);
  const auto second = test::validatedBackend();
  const test::FitRun b = test::runFitJob("sphere:L3", test::cgalMesh("blobby").string(), options, {}, *second);
  REQUIRE(a.outcome.positions.size() == b.outcome.positions.size());
  CHECK(std::memcmp(a.outcome.positions.data(), b.outcome.positions.data(), a.outcome.positions.size() * sizeof(glm::vec3)) == 0);
  test::requireNoValidationMessages(*first);
  test::requireNoValidationMessages(*second);
}
