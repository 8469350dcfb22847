#pragma once
// A coarser copy of a large closed surface, for the parts of a fit that need a closed surface but
// not every triangle of it (meshoptimizer's quadric edge-collapse simplifier, which keeps the
// surface's shape to a relative error and never collapses across an open border).
#include <cstddef>

#include "target/triangle_soup.h"

namespace sdm {

/// About `triangles` triangles, unused vertices removed. The caller checks the topology.
TriangleSoup simplifySurface(const TriangleSoup& surface, std::size_t triangles);

}  // namespace sdm
