#include "target/soup_repair.h"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include "target/cgal_surface.h"

namespace sdm {

SoupRepair repairAndOrientSoup(const TriangleSoup& input) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<cgal::Point> points;
  std::vector<cgal::Polygon> polygons;
  cgal::toCgalSoup(input, points, polygons);
  SoupRepair result;
  const std::size_t pointsBefore = points.size(), polygonsBefore = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  result.pointsRemoved = pointsBefore - std::min(pointsBefore, points.size());
  result.trianglesRemoved = polygonsBefore - polygons.size();
  const std::size_t pointsRepaired = points.size();
  result.orientable = PMP::orient_polygon_soup(points, polygons);
  result.pointsSplit = points.size() - pointsRepaired;
  result.soup.positions.reserve(points.size());
  for (const cgal::Point& p : points) result.soup.positions.push_back(cgal::toVec(p));
  result.soup.triangles.reserve(polygons.size());
  for (const cgal::Polygon& polygon : polygons)
    if (polygon.size() == 3) result.soup.triangles.push_back({polygon[0], polygon[1], polygon[2]});
  return result;
}

}  // namespace sdm
