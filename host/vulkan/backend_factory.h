#pragma once
// The backend a fit runs on, from what the user typed: --backend auto|cpu|vulkan and --device.
#include <memory>
#include <string>

#include "fit/fit_backend.h"

namespace sdm {

/// `choice`: "cpu" (CpuBackend with `threads`), "vulkan" (VulkanBackend on `device`: "" for the
/// best, an index or part of a name), or "auto" (Vulkan when a device is usable, else the CPU).
/// `description` says what was picked and, for auto, why ("vulkan on llvmpipe (...)", "cpu (2
/// threads; no usable Vulkan device: ...)").
/// Throws InputError (one line) for an unknown choice, for --device with the CPU backend, and
/// when Vulkan was asked for (by `vulkan` or by naming a device) but cannot be used.
std::unique_ptr<FitBackend> makeBackend(const std::string& choice, const std::string& device, int threads,
                                        std::string& description);

}  // namespace sdm
