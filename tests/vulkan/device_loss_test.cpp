// A device that stops answering gives a clear error, never a hang: every submission waits with a
// timeout, and once it has expired the device refuses all further work with the same message.
// (A real VK_ERROR_DEVICE_LOST cannot be provoked on lavapipe; a timeout takes the same path.)
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "core/random.h"
#include "shaders/shader_test_data.h"
#include "vk_check.h"
#include "vulkan/vulkan_backend.h"

using namespace sdm;

TEST_CASE("a submission past the fence timeout: DeviceLostError, then every call refuses", "[vulkan][device]") {
  const test::TestMesh sphere = test::sphereMesh(5);
  VulkanBackendOptions options;
  options.device.fenceTimeout = std::chrono::milliseconds(1);
  VulkanBackend backend(options);
  // bind() may or may not finish within a millisecond; the search below cannot: every query is
  // far outside the sphere, so each visits many empty cells (about a second of work on lavapipe).
  Random random(5);
  std::vector<WinnerQuery> queries(65536);
  for (WinnerQuery& q : queries) q = {40.0f * test::randomDirection(random), test::randomDirection(random)};
  std::vector<std::int32_t> winners(queries.size());
  std::string first;
  try {
    backend.bind(*sphere.topology, sphere.mesh.triangles, sphere.mesh.positions);
    backend.findWinners(queries, 1e30f, winners);
    FAIL("the search finished within 1 ms");
  } catch (const engine::DeviceLostError& e) {
    first = e.what();
  }
  INFO(first);
  CHECK(first.find("hung or lost") != std::string::npos);
  CHECK_THROWS_AS(backend.findWinners(queries, 1e30f, winners), engine::DeviceLostError);
  std::vector<glm::vec3> positions(sphere.mesh.positions.size());
  CHECK_THROWS_WITH(backend.getPositions(positions), first);
  // While the late work runs, the device's objects are leaked rather than destroyed under it;
  // once it has ended they are destroyed as usual (and the leak checker stays quiet).
  for (int wait = 0; wait < 3000 && backend.computeDevice().abandoned(); ++wait)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  CHECK(!backend.computeDevice().abandoned());
}
