#include "fit/target_map_beside.h"

#include <chrono>
#include <stdexcept>

#include "core/tuning.h"
#include "param/progressive_embedding.h"

namespace sdm {
namespace {

struct MapStopped : std::runtime_error {
  MapStopped() : std::runtime_error("the target's sphere map was stopped") {}
};

// The map thread's sink: silent, and throwing once the fit asks it to stop.
class StopWhenAsked final : public ProgressSink {
 public:
  explicit StopWhenAsked(const std::atomic<bool>& stop) : stop_(stop) {}
  void step(const std::string&, double, double, const char*) override { check(); }
  void done(const std::string&) override { check(); }

 private:
  void check() const {
    if (stop_.load(std::memory_order_relaxed)) throw MapStopped();
  }
  const std::atomic<bool>& stop_;
};

}  // namespace

TargetMapBeside::TargetMapBeside(const TargetSurface& target, bool beside) : target_(target) {
  if (beside)
    future_ = std::async(std::launch::async, [this] {
      StopWhenAsked sink(stop_);
      return targetSphereMap(target_, sink);
    });
}

TargetSphereMap TargetMapBeside::get(ProgressSink& progress) {
  if (!future_.valid()) return targetSphereMap(target_, progress);
  const auto period = std::chrono::duration<double>(tuning::kTargetMapWaitCheckSeconds);
  // The phase is the one the map shows when computed on the fit's thread; its share done is not
  // known here.
  const char* phase = ProgressiveOptions{}.phase;
  try {
    while (future_.wait_for(period) != std::future_status::ready) progress.step(phase, 0.0);
    progress.done(phase);
  } catch (...) {
    stop_.store(true);
    future_.wait();
    throw;
  }
  return future_.get();
}

}  // namespace sdm
