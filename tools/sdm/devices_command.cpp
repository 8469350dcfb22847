// sdm devices: the Vulkan devices this machine offers, with their type, driver, memory and
// compute limits, and the one `sdm fit` would pick by default. `--device N|NAME` names them.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "device_info.h"
#include "device_selection.h"
#include "instance.h"
#include "vk_check.h"

namespace sdm::cli {
namespace {

std::string bytesText(VkDeviceSize bytes) {
  char text[32];
  if (bytes >= (VkDeviceSize(1) << 30)) std::snprintf(text, sizeof text, "%.1f GiB", double(bytes) / double(1u << 30));
  else std::snprintf(text, sizeof text, "%.0f MiB", double(bytes) / double(1u << 20));
  return text;
}

nlohmann::json deviceJson(const engine::DeviceInfo& d, bool isDefault) {
  nlohmann::json heaps = nlohmann::json::array();
  for (const engine::MemoryHeapInfo& h : d.heaps) heaps.push_back({{"bytes", h.bytes}, {"device_local", h.deviceLocal}});
  return {{"index", d.index},
          {"name", d.name},
          {"type", engine::deviceTypeName(d.type)},
          {"default", isDefault},
          {"driver", d.driverName},
          {"driver_info", d.driverInfo},
          {"api_version", engine::apiVersionText(d.apiVersion)},
          {"vendor_id", d.vendorId},
          {"device_id", d.deviceId},
          {"memory_heaps", heaps},
          {"device_local_bytes", d.deviceLocalBytes},
          {"host_visible_device_local", d.hostVisibleDeviceLocal},
          {"compute_queue_family", d.computeQueueFamily ? nlohmann::json(*d.computeQueueFamily) : nlohmann::json(nullptr)},
          {"compute_queue_dedicated", d.computeQueueDedicated},
          {"timestamp_valid_bits", d.timestampValidBits},
          {"timestamp_period_ns", d.timestampPeriod},
          {"max_workgroup_invocations", d.maxWorkGroupInvocations},
          {"max_workgroup_size", {d.maxWorkGroupSize[0], d.maxWorkGroupSize[1], d.maxWorkGroupSize[2]}},
          {"max_workgroup_count", {d.maxWorkGroupCount[0], d.maxWorkGroupCount[1], d.maxWorkGroupCount[2]}},
          {"max_shared_memory_bytes", d.maxSharedMemoryBytes},
          {"max_push_constants_bytes", d.maxPushConstantsBytes},
          {"max_storage_buffer_range", d.maxStorageBufferRange},
          {"subgroup_size", d.subgroupSize},
          {"float_atomics", d.floatAtomics}};
}

void printText(const engine::DeviceInfo& d, bool isDefault) {
  auto row = [](const char* key, const std::string& value) { std::printf("    %-15s %s\n", key, value.c_str()); };
  std::printf("%u: %s%s\n", d.index, d.name.c_str(), isDefault ? "  (default)" : "");
  row("type", engine::deviceTypeName(d.type));
  row("driver", d.driverName + (d.driverInfo.empty() ? "" : " (" + d.driverInfo + ")") + ", Vulkan " +
                    engine::apiVersionText(d.apiVersion));
  std::string memory = "device-local " + bytesText(d.deviceLocalBytes) + " in " + std::to_string(d.heaps.size()) + " heap" +
                       (d.heaps.size() == 1 ? "" : "s");
  if (d.hostVisibleDeviceLocal) memory += ", mappable by the host";
  row("memory", memory);
  if (d.computeQueueFamily) {
    std::string queue = "family " + std::to_string(*d.computeQueueFamily) + (d.computeQueueDedicated ? " (compute only)" : " (with graphics)");
    if (d.timestampValidBits > 0) {
      char period[32];
      std::snprintf(period, sizeof period, "%g", double(d.timestampPeriod));
      queue += ", timestamps " + std::to_string(d.timestampValidBits) + " bits at " + period + " ns";
    } else {
      queue += ", no timestamps";
    }
    row("compute queue", queue);
  } else {
    row("compute queue", "none: this device cannot run sdm's kernels");
  }
  row("workgroups", std::to_string(d.maxWorkGroupInvocations) + " invocations, size " + std::to_string(d.maxWorkGroupSize[0]) +
                        "x" + std::to_string(d.maxWorkGroupSize[1]) + "x" + std::to_string(d.maxWorkGroupSize[2]) +
                        ", count " + std::to_string(d.maxWorkGroupCount[0]) + "x" + std::to_string(d.maxWorkGroupCount[1]) +
                        "x" + std::to_string(d.maxWorkGroupCount[2]));
  row("limits", "shared memory " + std::to_string(d.maxSharedMemoryBytes / 1024) + " KiB, push constants " +
                    std::to_string(d.maxPushConstantsBytes) + " B, storage buffers " + bytesText(d.maxStorageBufferRange) +
                    ", subgroup " + std::to_string(d.subgroupSize));
  row("float atomics", d.floatAtomics ? "yes (not needed)" : "no (not needed)");
}

}  // namespace

void addDevicesCommand(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("devices", "List the Vulkan devices (for --backend vulkan --device N|NAME)");
  command->add_flag("--json", *json, "Print the list as JSON");
  command->callback([json] {
    std::vector<engine::DeviceInfo> devices;
    std::string problem;
    try {
      const engine::Instance instance;
      devices = engine::describeDevices(instance);
    } catch (const engine::VulkanError& e) {
      problem = e.what();
    }
    std::optional<std::size_t> chosen;
    try {
      if (!devices.empty()) chosen = engine::selectDevice(devices, "");
    } catch (const engine::DeviceSelectionError&) {
    }
    if (*json) {
      nlohmann::json out = {{"devices", nlohmann::json::array()}};
      for (std::size_t i = 0; i < devices.size(); ++i) out["devices"].push_back(deviceJson(devices[i], chosen == i));
      if (!problem.empty()) out["error"] = problem;
      std::cout << out.dump(2) << "\n";
      return;
    }
    if (devices.empty()) {
      std::printf("no Vulkan devices%s\n", problem.empty() ? "" : (": " + problem).c_str());
      std::printf("sdm fit runs on the CPU backend.\n");
      return;
    }
    for (std::size_t i = 0; i < devices.size(); ++i) printText(devices[i], chosen == i);
  });
}

}  // namespace sdm::cli
