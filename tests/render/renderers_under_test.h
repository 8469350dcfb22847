#pragma once
// The renderers that picture tests run against: the software rasterizer, and the Vulkan renderer
// (lavapipe in CI) with the Khronos validation layer and its synchronization checks on, so that
// every prediction checks both and any validation message fails the test.
#include <memory>

#include "render/renderer.h"

namespace sdm::test {

/// RendererChoice::Software or RendererChoice::Vulkan (validated); fails the test when the
/// Vulkan renderer cannot start.
std::unique_ptr<Renderer> rendererUnderTest(RendererChoice choice);

/// Fails the test with the layer's messages, if a Vulkan renderer recorded any.
void requireNoValidationMessages(Renderer& renderer);

/// How closely two pictures of one size agree: the mean absolute difference per channel (in
/// levels of 255) and the fraction of pixels whose channels all differ by at most `levels`.
struct PictureAgreement {
  double meanDifference = 0.0;
  double fractionWithin = 0.0;
};
PictureAgreement compareImages(const Image& a, const Image& b, int levels = 3);

}  // namespace sdm::test
