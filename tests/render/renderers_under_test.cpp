#include "renderers_under_test.h"

#include <catch2/catch.hpp>

#include <cstdlib>

#include "render/vulkan_renderer.h"

namespace sdm::test {

std::unique_ptr<Renderer> rendererUnderTest(RendererChoice choice) {
  if (choice == RendererChoice::Software) return makeSoftwareRenderer();
  engine::DeviceOptions options;
  options.validation = true;
  options.synchronizationValidation = true;
  try {
    return std::make_unique<VulkanRenderer>(options);
  } catch (const std::exception& e) {
    FAIL("the Vulkan renderer cannot start (lavapipe and vulkan-validationlayers are needed): " << e.what());
  }
  return nullptr;
}

void requireNoValidationMessages(Renderer& renderer) {
  auto* vulkan = dynamic_cast<VulkanRenderer*>(&renderer);
  if (!vulkan) return;
  const engine::ValidationMessages& messages = vulkan->device().validationMessages();
  INFO(messages.joined());
  REQUIRE(messages.count() == 0);
}

PictureAgreement compareImages(const Image& a, const Image& b, int levels) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  PictureAgreement agreement;
  const std::size_t pixels = std::size_t(a.width) * a.height;
  if (pixels == 0) return agreement;
  double total = 0.0;
  std::size_t within = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    int largest = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(a.rgb[3 * p + c]) - int(b.rgb[3 * p + c]));
      total += d;
      largest = std::max(largest, d);
    }
    within += largest <= levels;
  }
  agreement.meanDifference = total / double(3 * pixels);
  agreement.fractionWithin = double(within) / double(pixels);
  return agreement;
}

}  // namespace sdm::test
