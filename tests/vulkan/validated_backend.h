#pragma once
// Test helpers for everything that runs on a Vulkan device (lavapipe in CI): backends and
// devices with the Khronos validation layer and its synchronization checks on, and a check that
// fails the test on any message the layer recorded.
#include <catch2/catch.hpp>

#include <memory>

#include "vulkan/vulkan_backend.h"

namespace sdm::test {

inline engine::DeviceOptions validatedDeviceOptions() {
  engine::DeviceOptions options;
  options.validation = true;
  options.synchronizationValidation = true;
  return options;
}

inline std::unique_ptr<VulkanBackend> validatedBackend(KernelTuning tuning = {},
                                                       engine::MemoryStrategy memory = engine::MemoryStrategy::Auto) {
  VulkanBackendOptions options;
  options.device = validatedDeviceOptions();
  options.device.memory = memory;
  options.tuning = tuning;
  return std::make_unique<VulkanBackend>(options);
}

/// Fails the test with the layer's messages, if it recorded any.
inline void requireNoValidationMessages(const engine::ValidationMessages& messages) {
  INFO(messages.joined());
  REQUIRE(messages.count() == 0);
}
inline void requireNoValidationMessages(VulkanBackend& backend) {
  requireNoValidationMessages(backend.computeDevice().validationMessages());
}

}  // namespace sdm::test
