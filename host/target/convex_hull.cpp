#include "target/convex_hull.h"

#include <CGAL/convex_hull_3.h>

#include "target/cgal_surface.h"

namespace sdm {

TriangleSoup convexHull(std::span<const glm::vec3> points) {
  std::vector<cgal::Point> cgalPoints;
  cgalPoints.reserve(points.size());
  for (const glm::vec3& p : points) cgalPoints.push_back(cgal::toPoint(p));
  cgal::SurfaceMesh hull;
  CGAL::convex_hull_3(cgalPoints.begin(), cgalPoints.end(), hull);
  return cgal::toSoup(hull);
}

}  // namespace sdm
