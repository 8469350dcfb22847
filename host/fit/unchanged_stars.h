#pragma once
// Which stars a repair need not try again. A repair's try of vertex v reads only v's ring on the
// sphere and on the target and the faces whose boxes meet the box its candidates span (where v's
// faces may go); when that try found no better place and, since then, nothing in the ring has
// moved and no move has touched that box, trying again would find nothing again. The repair
// records each failed try with its box and each move with the box it swept, and asks before
// trying a vertex whether anything it read has changed.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "geometry/outward_box.h"

namespace sdm {

class UnchangedStars {
 public:
  explicit UnchangedStars(std::size_t vertices)
      : failedAt_(vertices, kNone), checkedUpTo_(vertices, 0), read_(vertices), lastMove_(vertices, kNone) {}

  /// v's try found nothing; it read v's ring and the faces meeting `read`.
  void failed(std::uint32_t v, const OutwardBox& read);
  /// v moved; its faces swept `swept` (their boxes before and after).
  void moved(std::uint32_t v, const OutwardBox& swept);
  /// Whether v's last try found nothing and nothing it read has moved since (`ring`: v's ring).
  bool unchanged(std::uint32_t v, std::span<const std::uint32_t> ring);

 private:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> failedAt_;    // per vertex: moves_.size() when its try failed, or kNone
  std::vector<std::size_t> checkedUpTo_;  // per vertex: moves before this index are known not to touch it
  std::vector<OutwardBox> read_;
  std::vector<std::size_t> lastMove_;  // per vertex: index of its last move, or kNone
  std::vector<OutwardBox> moves_;  // what each move swept, in order
};

}  // namespace sdm
