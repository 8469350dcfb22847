#include "geometry/embree_device.h"

#include <cstdlib>
#include <mutex>
#include <stdexcept>

namespace sdm {
namespace {

std::mutex g_errorMutex;
std::string g_lastError;

void recordError(void*, RTCError code, const char* message) {
  std::lock_guard lock(g_errorMutex);
  g_lastError = "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (message ? message : "");
}

}  // namespace

EmbreeDevice::EmbreeDevice() {
  // SDM_EMBREE_CONFIG is Embree's own configuration string ("max_isa=sse2", "verbose=1"): the
  // tests run fits with narrower instruction sets than the machine's through it.
  device_ = rtcNewDevice(std::getenv("SDM_EMBREE_CONFIG"));
  if (!device_) throw std::runtime_error("cannot create an Embree device (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  rtcSetDeviceErrorFunction(device_, recordError, nullptr);
}

EmbreeDevice::~EmbreeDevice() {
  if (device_) rtcReleaseDevice(device_);
}

EmbreeDevice& EmbreeDevice::shared() {
  static EmbreeDevice device;
  return device;
}

void EmbreeDevice::check(const char* what) const {
  std::lock_guard lock(g_errorMutex);
  if (!g_lastError.empty()) {
    const std::string message = std::string(what) + ": " + g_lastError;
    g_lastError.clear();
    throw std::runtime_error(message);
  }
}

}  // namespace sdm
