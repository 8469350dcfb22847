#pragma once
// The process's peak resident memory so far, as the reports give it.
#include <sys/resource.h>

namespace sdm {

/// Peak resident set size in megabytes (getrusage's ru_maxrss, which Linux gives in kilobytes).
inline double peakMemoryMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

}  // namespace sdm
