#pragma once
// Summaries of a set of point-to-surface distances.
#include <span>

namespace sdm {

/// In the mesh's own units.
struct DistanceStats {
  double max = 0, p95 = 0, mean = 0;
};

/// Largest value, 95th percentile (nearest rank: the smallest value that at least 95 % of the
/// values do not exceed) and arithmetic mean, every value weighing the same. All 0 when empty.
DistanceStats summarizeDistances(std::span<const float> distances);

/// Fraction of `distances` that are <= `threshold` (1 when empty: nothing is left uncovered).
double fractionWithin(std::span<const float> distances, double threshold);

}  // namespace sdm
