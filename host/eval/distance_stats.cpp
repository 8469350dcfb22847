#include "eval/distance_stats.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sdm {

DistanceStats summarizeDistances(std::span<const float> distances) {
  DistanceStats stats;
  if (distances.empty()) return stats;
  std::vector<float> sorted(distances.begin(), distances.end());
  // Nearest rank: index ceil(0.95 n) - 1 of the sorted values.
  const std::size_t rank = std::size_t(std::ceil(0.95 * double(sorted.size())));
  const auto nth = sorted.begin() + std::ptrdiff_t(std::max<std::size_t>(rank, 1) - 1);
  std::nth_element(sorted.begin(), nth, sorted.end());
  stats.p95 = *nth;
  stats.max = *std::max_element(nth, sorted.end());
  double sum = 0.0;
  for (float d : distances) sum += d;  // in input order: the same sum every run
  stats.mean = sum / double(distances.size());
  return stats;
}

double fractionWithin(std::span<const float> distances, double threshold) {
  if (distances.empty()) return 1.0;
  const auto within = std::count_if(distances.begin(), distances.end(), [&](float d) { return double(d) <= threshold; });
  return double(within) / double(distances.size());
}

}  // namespace sdm
