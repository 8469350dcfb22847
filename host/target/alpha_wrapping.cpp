#include "target/alpha_wrapping.h"

#include <CGAL/alpha_wrap_3.h>

#include "target/cgal_surface.h"

namespace sdm {

TriangleSoup alphaWrap(const TriangleSoup& soup, double alpha, double offset) {
  std::vector<cgal::Point> points;
  std::vector<cgal::Polygon> polygons;
  cgal::toCgalSoup(soup, points, polygons);
  cgal::SurfaceMesh wrap;
  cgal::reseedCgalRandom();
  if (polygons.empty()) CGAL::alpha_wrap_3(points, alpha, offset, wrap);
  else CGAL::alpha_wrap_3(points, polygons, alpha, offset, wrap);
  TriangleSoup result = cgal::toSoup(wrap);
  canonicalOrder(result);
  return result;
}

}  // namespace sdm
