#pragma once
// The clock every stage's "seconds" in a report is measured with.
#include <chrono>

namespace sdm {

using Clock = std::chrono::steady_clock;

/// Seconds from `start` to now.
inline double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace sdm
