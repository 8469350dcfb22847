#include "geometry/ring_neighbourhood.h"

namespace sdm {

void RingNeighbourhood::collect(std::uint32_t centre, std::uint32_t maxRing, std::vector<RingMember>& out) {
  if (++generation_ == 0) {  // wrapped: clear the stamps once every 4 billion searches
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    generation_ = 1;
  }
  out.clear();
  out.push_back({centre, 0});
  stamp_[centre] = generation_;
  // `out` doubles as the queue: members are appended ring by ring.
  for (std::size_t head = 0; head < out.size(); ++head) {
    const RingMember member = out[head];
    if (member.ring == maxRing) continue;
    for (std::uint32_t next : topology_.ring(member.vertex)) {
      if (stamp_[next] == generation_) continue;
      stamp_[next] = generation_;
      out.push_back({next, member.ring + 1});
    }
  }
}

}  // namespace sdm
