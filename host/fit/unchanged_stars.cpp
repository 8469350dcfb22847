#include "fit/unchanged_stars.h"

namespace sdm {

void UnchangedStars::failed(std::uint32_t v, const OutwardBox& read) {
  failedAt_[v] = moves_.size();
  checkedUpTo_[v] = moves_.size();
  read_[v] = read;
}

void UnchangedStars::moved(std::uint32_t v, const OutwardBox& swept) {
  lastMove_[v] = moves_.size();
  failedAt_[v] = kNone;
  moves_.push_back(swept);
}

bool UnchangedStars::unchanged(std::uint32_t v, std::span<const std::uint32_t> ring) {
  if (failedAt_[v] == kNone) return false;
  for (std::uint32_t u : ring)
    if (lastMove_[u] != kNone && lastMove_[u] >= failedAt_[v]) return failedAt_[v] = kNone, false;
  // Each move is compared with v's box once: the moves already passed are remembered.
  for (std::size_t m = checkedUpTo_[v]; m < moves_.size(); ++m)
    if (moves_[m].meets(read_[v])) return failedAt_[v] = kNone, false;
  checkedUpTo_[v] = moves_.size();
  return true;
}

}  // namespace sdm
