#pragma once
// Which physical device to compute on: what `--device` names (an index or part of a name), or
// else the best usable one - discrete GPU, then integrated, virtual, CPU - in enumeration order.
#include <span>
#include <stdexcept>
#include <string>

#include "device_info.h"

namespace sdm::engine {

/// No device matches the choice, or none can compute. The message is one line for the user.
class DeviceSelectionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Smaller is preferred: discrete 0, integrated 1, virtual 2, CPU 3, other 4.
int deviceTypeRank(VkPhysicalDeviceType type);

/// `choice` is "" (the best), a decimal index into `devices`, or a case-insensitive substring
/// of a device name ("llvmpipe", "H100"). Returns the position in `devices`.
std::size_t selectDevice(std::span<const DeviceInfo> devices, const std::string& choice);

}  // namespace sdm::engine
