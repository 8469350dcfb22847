#pragma once
// From a consistently oriented soup to closed pieces: borders that coincide are stitched, the soup
// is split into its connected pieces, and every boundary cycle of a piece (a hole, the open side of
// a scan) is closed by a refined and faired patch (CGAL's triangulate_refine_and_fair_hole, Liepa
// 2003); each piece is turned outward.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "target/triangle_soup.h"

namespace sdm {

struct ClosedPiece {
  TriangleSoup surface;
  std::vector<std::uint8_t> onData;  // per triangle: 1 for the input's, 0 for the patches
  double dataArea = 0.0;             // of its input triangles
  bool closed = false;               // every hole was closed
};

struct ClosedPieces {
  std::vector<ClosedPiece> pieces;  // the kept pieces, largest data area first
  std::size_t bordersStitched = 0;  // border edge pairs at one place joined into one edge
  std::size_t components = 0;       // connected pieces of the input, once stitched
  std::size_t componentsDropped = 0;
  double areaDropped = 0.0;         // of the pieces dropped
  std::size_t holes = 0;
  std::size_t holesClosed = 0;
  std::size_t holeVerticesAdded = 0;  // by the patches' refinement
  double areaAdded = 0.0;             // by the patches
  std::size_t turnedOutward = 0;      // pieces whose triangles were turned to face outward
  bool closed() const;                // every kept piece is closed
};

/// Pieces whose area is below `minAreaShare` of the whole are dropped (loose bits of a scan).
ClosedPieces closePieces(const TriangleSoup& oriented, double minAreaShare);

}  // namespace sdm
