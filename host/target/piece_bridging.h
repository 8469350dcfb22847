#pragma once
// Pieces of a target that lie apart (a scan cut through an ear, a figure and its base) joined into
// one genus-0 surface: each piece, nearest first, gets a thin three-sided tube to the nearest point
// of those already joined (a connected sum, which adds no handle). The tube is made, not data.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "target/surface_closing.h"
#include "target/triangle_soup.h"

namespace sdm {

struct BridgedPieces {
  TriangleSoup surface;
  std::vector<std::uint8_t> onData;  // per triangle: the pieces' labels, 0 for the tubes
  std::size_t bridges = 0;
  double longestBridge = 0.0;        // length of the longest tube
};

/// `pieces`: closed and outward. Nothing when two pieces touch or one lies inside another (a tube
/// cannot join them cleanly: they are wrapped instead): their closest points nearer than `minGap`.
std::optional<BridgedPieces> bridgePieces(const std::vector<ClosedPiece>& pieces, double minGap);

}  // namespace sdm
