#pragma once
// First stage of every mesh target: a polygon soup made consistent (CGAL Polygon Mesh Processing's
// repair_polygon_soup and orient_polygon_soup): duplicate points welded, repeated and degenerate
// polygons dropped, and the triangles oriented consistently, splitting points where the surface is
// not manifold so that every edge has at most two triangles and every vertex one fan.
#include <cstddef>

#include "target/triangle_soup.h"

namespace sdm {

struct SoupRepair {
  TriangleSoup soup;
  std::size_t pointsRemoved = 0;     // welded with another point at the same position, or unused
  std::size_t trianglesRemoved = 0;  // repeated, or with a repeated corner
  std::size_t pointsSplit = 0;       // added so that every edge and vertex is manifold
  bool orientable = true;            // oriented without splitting any point
};

SoupRepair repairAndOrientSoup(const TriangleSoup& input);

}  // namespace sdm
