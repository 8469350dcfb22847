#include "device_selection.h"

#include <algorithm>
#include <cctype>

namespace sdm::engine {
namespace {

std::string lowercase(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

bool isIndex(const std::string& text) {
  return !text.empty() && text.size() < 6 && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string listing(std::span<const DeviceInfo> devices) {
  std::string text;
  for (const DeviceInfo& d : devices) text += (text.empty() ? "" : ", ") + std::to_string(d.index) + ": " + d.name;
  return text.empty() ? "none" : text;
}

}  // namespace

int deviceTypeRank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

std::size_t selectDevice(std::span<const DeviceInfo> devices, const std::string& choice) {
  if (devices.empty()) throw DeviceSelectionError("no Vulkan device found (is a Vulkan driver installed? see `sdm devices`)");
  if (choice.empty()) {
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < devices.size(); ++i) {
      if (!devices[i].usable()) continue;
      if (!best || deviceTypeRank(devices[i].type) < deviceTypeRank(devices[*best].type)) best = i;
    }
    if (!best) throw DeviceSelectionError("no Vulkan device has a compute queue (devices: " + listing(devices) + ")");
    return *best;
  }
  std::optional<std::size_t> found;
  if (isIndex(choice)) {
    const std::size_t index = std::stoul(choice);
    for (std::size_t i = 0; i < devices.size(); ++i)
      if (devices[i].index == index) found = i;
    if (!found)
      throw DeviceSelectionError("--device " + choice + ": there is no Vulkan device " + choice + " (devices: " +
                                 listing(devices) + ")");
  } else {
    const std::string wanted = lowercase(choice);
    for (std::size_t i = 0; i < devices.size() && !found; ++i)
      if (lowercase(devices[i].name).find(wanted) != std::string::npos) found = i;
    if (!found)
      throw DeviceSelectionError("--device " + choice + ": no Vulkan device name contains '" + choice +
                                 "' (devices: " + listing(devices) + ")");
  }
  if (!devices[*found].usable())
    throw DeviceSelectionError("--device " + choice + ": " + devices[*found].name + " has no compute queue");
  return *found;
}

}  // namespace sdm::engine
