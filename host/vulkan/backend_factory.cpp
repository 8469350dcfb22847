#include "vulkan/backend_factory.h"

#include <stdexcept>

#include "core/errors.h"
#include "device_info.h"
#include "device_selection.h"
#include "instance.h"
#include "fit/cpu_backend.h"
#include "vk_check.h"
#include "vulkan/vulkan_backend.h"

namespace sdm {
namespace {

// VulkanBackend, or the one-line reason it cannot be made.
std::unique_ptr<VulkanBackend> tryVulkan(const std::string& device, std::string& reason) {
  try {
    VulkanBackendOptions options;
    options.device.device = device;
    options.device.validation = engine::validationRequestedByEnvironment();
    return std::make_unique<VulkanBackend>(options);
  } catch (const engine::DeviceSelectionError& e) {
    reason = e.what();
  } catch (const engine::VulkanError& e) {
    reason = e.what();
  } catch (const std::invalid_argument& e) {  // a device whose limits cannot run the kernels
    reason = e.what();
  }
  return nullptr;
}

// The name of the device `--backend vulkan` would take when it is a CPU driver, else "" (also
// when there is no device: tryVulkan then says why).
std::string onlyCpuDriver() {
  try {
    const engine::Instance instance;
    const std::vector<engine::DeviceInfo> devices = engine::describeDevices(instance);
    const engine::DeviceInfo& best = devices[engine::selectDevice(devices, "")];
    return best.type == VK_PHYSICAL_DEVICE_TYPE_CPU ? best.name : std::string();
  } catch (const engine::VulkanError&) {
  } catch (const engine::DeviceSelectionError&) {
  }
  return {};
}

}  // namespace

std::unique_ptr<FitBackend> makeBackend(const std::string& choice, const std::string& device, int threads,
                                        std::string& description) {
  if (choice == "cpu") {
    if (!device.empty())
      throw InputError("--device " + device + ": names a Vulkan device, but --backend cpu computes on the CPU");
    auto backend = std::make_unique<CpuBackend>(threads);
    description = "cpu (" + backend->device() + ")";
    return backend;
  }
  if (choice != "vulkan" && choice != "auto")
    throw InputError("--backend: unknown backend '" + choice + "' (auto, cpu or vulkan)");

  std::string reason;
  // auto takes a GPU. A CPU driver (lavapipe) runs the same kernels on the same cores as the CPU
  // backend, only slower (docs/vulkan-backend.md), so auto leaves it to an explicit --backend
  // vulkan - and finds that out from the device list, before building any pipeline.
  const bool automatic = choice == "auto" && device.empty();
  const std::string cpuDriver = automatic ? onlyCpuDriver() : std::string();
  std::unique_ptr<VulkanBackend> vulkan = cpuDriver.empty() ? tryVulkan(device, reason) : nullptr;
  if (vulkan) {
    description = "vulkan on " + vulkan->device();
    return vulkan;
  }
  if (!cpuDriver.empty()) reason = "the only Vulkan device, " + cpuDriver + ", is a CPU driver; --backend vulkan uses it";
  if (choice == "vulkan" || !device.empty())
    throw InputError("--backend " + choice + ": no usable Vulkan device: " + reason);
  auto backend = std::make_unique<CpuBackend>(threads);
  description = "cpu (" + backend->device() + (cpuDriver.empty() ? "; no usable Vulkan device: " : "; ") + reason + ")";
  return backend;
}

}  // namespace sdm
