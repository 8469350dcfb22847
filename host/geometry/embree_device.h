#pragma once
// One Embree device per process, with an error callback that turns Embree's errors into exceptions
// at the next checkpoint (Embree cannot throw through its C callbacks).
#include <embree3/rtcore.h>

#include <string>

namespace sdm {

class EmbreeDevice {
 public:
  /// The shared device, created on first use (thread-safe).
  static EmbreeDevice& shared();
  RTCDevice handle() const { return device_; }
  /// Throws std::runtime_error naming `what` if Embree reported an error since the last check.
  void check(const char* what) const;

  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

 private:
  EmbreeDevice();
  ~EmbreeDevice();
  RTCDevice device_ = nullptr;
};

}  // namespace sdm
