#pragma once
// Progress reporting from long computations to whoever shows it (a terminal line, JSON lines, or
// nothing). Computations call step() often; sinks throttle what they show.
#include <string>

namespace sdm {

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  /// `fraction` of `phase` is done; `rate` items per second of `unit` (0 if not meaningful).
  virtual void step(const std::string& phase, double fraction, double rate = 0.0, const char* unit = "") = 0;
  /// `phase` finished.
  virtual void done(const std::string& phase) = 0;
};

/// Shows nothing.
class SilentProgress final : public ProgressSink {
 public:
  void step(const std::string&, double, double, const char*) override {}
  void done(const std::string&) override {}
};

}  // namespace sdm
