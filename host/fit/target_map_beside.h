#pragma once
// The target's sphere map computed beside the learning, on a thread of its own: it depends on the
// target only, and much of the learning is sequential. That thread shows no progress (the fit's
// sink belongs to the fit's thread); instead, while the fit waits for the map, it asks its own
// sink every tuning::kTargetMapWaitCheckSeconds, and when the sink throws (a timeout, Ctrl-C) the
// map's computation is stopped at its next step and the sink's exception goes on.
#include <atomic>
#include <future>

#include "core/progress.h"
#include "fit/sphere_maps.h"

namespace sdm {

class TargetMapBeside {
 public:
  /// `beside` false: nothing starts now, and get() computes the map on the caller's thread.
  TargetMapBeside(const TargetSurface& target, bool beside);
  /// Waits for the map, or computes it, with `progress`.
  TargetSphereMap get(ProgressSink& progress);

 private:
  const TargetSurface& target_;
  std::atomic<bool> stop_{false};
  std::future<TargetSphereMap> future_;  // last: its destructor waits for the thread, which reads stop_
};

}  // namespace sdm
