#include "vk_check.h"

namespace sdm::engine {

std::string resultName(VkResult result) {
  switch (result) {
#define SDM_RESULT_NAME(r) \
  case r: return #r;
    SDM_RESULT_NAME(VK_SUCCESS)
    SDM_RESULT_NAME(VK_NOT_READY)
    SDM_RESULT_NAME(VK_TIMEOUT)
    SDM_RESULT_NAME(VK_EVENT_SET)
    SDM_RESULT_NAME(VK_EVENT_RESET)
    SDM_RESULT_NAME(VK_INCOMPLETE)
    SDM_RESULT_NAME(VK_ERROR_OUT_OF_HOST_MEMORY)
    SDM_RESULT_NAME(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    SDM_RESULT_NAME(VK_ERROR_INITIALIZATION_FAILED)
    SDM_RESULT_NAME(VK_ERROR_DEVICE_LOST)
    SDM_RESULT_NAME(VK_ERROR_MEMORY_MAP_FAILED)
    SDM_RESULT_NAME(VK_ERROR_LAYER_NOT_PRESENT)
    SDM_RESULT_NAME(VK_ERROR_EXTENSION_NOT_PRESENT)
    SDM_RESULT_NAME(VK_ERROR_FEATURE_NOT_PRESENT)
    SDM_RESULT_NAME(VK_ERROR_INCOMPATIBLE_DRIVER)
    SDM_RESULT_NAME(VK_ERROR_TOO_MANY_OBJECTS)
    SDM_RESULT_NAME(VK_ERROR_FORMAT_NOT_SUPPORTED)
    SDM_RESULT_NAME(VK_ERROR_FRAGMENTED_POOL)
    SDM_RESULT_NAME(VK_ERROR_UNKNOWN)
    SDM_RESULT_NAME(VK_ERROR_OUT_OF_POOL_MEMORY)
    SDM_RESULT_NAME(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    SDM_RESULT_NAME(VK_ERROR_FRAGMENTATION)
    SDM_RESULT_NAME(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    SDM_RESULT_NAME(VK_PIPELINE_COMPILE_REQUIRED)
    SDM_RESULT_NAME(VK_ERROR_VALIDATION_FAILED_EXT)
#undef SDM_RESULT_NAME
    default: return "VkResult(" + std::to_string(int(result)) + ")";
  }
}

std::string sourceLocation(const char* file, int line) {
  std::string path = file;
  for (const char* top : {"/engine/", "/host/", "/tools/", "/tests/"}) {
    const std::size_t at = path.rfind(top);
    if (at != std::string::npos) {
      path = path.substr(at + 1);
      break;
    }
  }
  return path + ":" + std::to_string(line);
}

void checkVk(VkResult result, const char* call, const char* file, int line) {
  if (result == VK_SUCCESS) return;
  const std::string where = " (" + sourceLocation(file, line) + ")";
  if (result == VK_ERROR_DEVICE_LOST)
    throw DeviceLostError(std::string(call) + " failed with VK_ERROR_DEVICE_LOST: the Vulkan device was lost (a driver "
                                              "reset, a hang or a crash) and cannot be used again" + where,
                          result);
  throw VulkanError(std::string(call) + " failed with " + resultName(result) + where, result);
}

}  // namespace sdm::engine
