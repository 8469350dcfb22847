#pragma once
// The Vulkan instance: Vulkan 1.2, and on request the Khronos validation layer with a debug
// messenger that records every warning and error in ValidationMessages (optionally with the
// layer's synchronization validation, which checks the barriers).
#include <vulkan/vulkan.h>

#include <memory>
#include <vector>

#include "validation_messages.h"

namespace sdm::engine {

struct InstanceOptions {
  bool validation = false;                 // VK_LAYER_KHRONOS_validation and a debug messenger
  bool synchronizationValidation = false;  // also check hazards between commands (slower)
};

/// True when SDM_VULKAN_VALIDATION is set to something other than "0" or "".
bool validationRequestedByEnvironment();

class Instance {
 public:
  /// Throws VulkanError when there is no Vulkan loader or driver, or when validation was asked
  /// for and the layer is not installed.
  explicit Instance(const InstanceOptions& options = {});
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance handle() const { return instance_; }
  bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }
  /// Messages recorded so far (always empty without validation).
  ValidationMessages& validationMessages() { return *messages_; }
  const ValidationMessages& validationMessages() const { return *messages_; }
  std::vector<VkPhysicalDevice> physicalDevices() const;

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  std::unique_ptr<ValidationMessages> messages_;  // stable address for the callback
};

}  // namespace sdm::engine
