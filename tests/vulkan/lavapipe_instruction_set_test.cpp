// The Vulkan backend's fit does not depend on the instruction set lavapipe compiles its kernels
// for: Mesa's llvmpipe limited to SSE4.1 (GALLIUM_OVERRIDE_CPU_CAPS) and to 128-bit vectors
// (LP_NATIVE_VECTOR_WIDTH) writes the same bytes as with the machine's widest set. On a GPU the
// variables do nothing and the files match trivially.
#include <catch2/catch.hpp>

#include "support/test_support.h"

using namespace sdm::test;

namespace {

struct VulkanFit {
  std::string bytes;
  std::string log;  // stderr: its first line names the device
};

VulkanFit vulkanFit(const std::string& environment, const std::filesystem::path& output) {
  const CommandResult run = runCommand(environment + " " + shellQuote(SDM_CLI_PATH) + " fit sphere:L3 " +
                                       shellQuote(assetPath("cow.off").string()) + " --backend vulkan --seed 3 -o " +
                                       shellQuote(output.string()));
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  return {readFile(output), run.err};
}

}  // namespace

TEST_CASE("a Vulkan fit comes out the same on every instruction set lavapipe compiles for", "[vulkan][fit]") {
  const auto dir = scratchDir("lavapipe-instruction-set");
  const VulkanFit widest = vulkanFit("env", dir / "widest.glb");
  const VulkanFit sse41 = vulkanFit("GALLIUM_OVERRIDE_CPU_CAPS=sse4.1", dir / "sse41.glb");
  const VulkanFit narrow = vulkanFit("LP_NATIVE_VECTOR_WIDTH=128", dir / "narrow.glb");
  CHECK(sse41.bytes == widest.bytes);
  CHECK(narrow.bytes == widest.bytes);
  // On lavapipe the variables took effect: its device name gives the vector width.
  if (widest.log.find("llvmpipe") != std::string::npos) {
    CHECK(sse41.log.find("128 bits") != std::string::npos);
    CHECK(narrow.log.find("128 bits") != std::string::npos);
  }
}
