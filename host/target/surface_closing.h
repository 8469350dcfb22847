#pragma once
// From a consistently oriented soup to one closed surface: borders that coincide are stitched, the
// largest connected piece is kept,
// every boundary cycle (a hole, the open side of a scan) is closed by a refined and faired patch
// (CGAL's triangulate_refine_and_fair_hole, Liepa 2003), and the result is turned outward.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "target/triangle_soup.h"

namespace sdm {

struct ClosedSurface {
  TriangleSoup surface;            // valid only when `closed`
  std::vector<std::uint8_t> onData;  // per triangle of `surface`: 1 for the input's, 0 for the patches
  bool closed = false;             // every hole was closed
  std::size_t bordersStitched = 0;  // border edge pairs at one place joined into one edge
  std::size_t components = 0;      // connected pieces of the input, once stitched
  std::size_t componentsDropped = 0;
  double areaDropped = 0.0;        // of the pieces dropped
  std::size_t holes = 0;
  std::size_t holesClosed = 0;
  std::size_t holeVerticesAdded = 0;  // by the patches' refinement
  double areaAdded = 0.0;          // by the patches
  bool reversed = false;           // its triangles were turned to face outward
};

ClosedSurface closeLargestComponent(const TriangleSoup& oriented);

}  // namespace sdm
