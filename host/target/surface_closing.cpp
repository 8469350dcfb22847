#include "target/surface_closing.h"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include "target/cgal_surface.h"

namespace sdm {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using cgal::SurfaceMesh;

// Keeps the connected piece of largest area; returns the pieces' count, and the count and area of
// those removed.
std::size_t keepLargestComponent(SurfaceMesh& mesh, std::size_t& dropped, double& areaDropped) {
  auto [faceComponent, created] = mesh.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:component", 0);
  const std::size_t count = PMP::connected_components(mesh, faceComponent);
  std::vector<double> area(count, 0.0);
  for (SurfaceMesh::Face_index f : mesh.faces()) area[faceComponent[f]] += PMP::face_area(f, mesh);
  const std::size_t largest = std::size_t(std::max_element(area.begin(), area.end()) - area.begin());
  dropped = count - 1;
  areaDropped = 0.0;
  for (std::size_t c = 0; c < count; ++c)
    if (c != largest) areaDropped += area[c];
  if (count > 1) PMP::keep_connected_components(mesh, std::vector<std::size_t>{largest}, faceComponent);
  mesh.remove_property_map(faceComponent);
  mesh.collect_garbage();
  return count;
}

}  // namespace

ClosedSurface closeLargestComponent(const TriangleSoup& oriented) {
  ClosedSurface result;
  std::vector<cgal::Point> points;
  std::vector<cgal::Polygon> polygons;
  cgal::toCgalSoup(oriented, points, polygons);
  SurfaceMesh mesh;
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return result;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (mesh.number_of_faces() == 0) return result;
  // Edges that orienting split apart (a non-manifold edge becomes two borders) are joined again
  // wherever joining them keeps the surface manifold.
  result.bordersStitched = PMP::stitch_borders(mesh);
  result.components = keepLargestComponent(mesh, result.componentsDropped, result.areaDropped);

  auto onData = mesh.add_property_map<SurfaceMesh::Face_index, std::uint8_t>("f:on_data", 0).first;
  for (SurfaceMesh::Face_index f : mesh.faces()) onData[f] = 1;  // the patches' faces keep the default 0
  std::vector<SurfaceMesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(cycles));
  result.holes = cycles.size();
  for (SurfaceMesh::Halfedge_index h : cycles) {
    std::vector<SurfaceMesh::Face_index> patch;
    std::vector<SurfaceMesh::Vertex_index> added;
    PMP::triangulate_refine_and_fair_hole(mesh, h, std::back_inserter(patch), std::back_inserter(added));
    if (patch.empty()) continue;  // no triangulation found: the surface stays open
    ++result.holesClosed;
    result.holeVerticesAdded += added.size();
    for (SurfaceMesh::Face_index f : patch) result.areaAdded += PMP::face_area(f, mesh);
  }
  result.closed = CGAL::is_closed(mesh);
  if (!result.closed) return result;
  result.surface = cgal::toSoup(mesh);
  for (SurfaceMesh::Face_index f : mesh.faces()) result.onData.push_back(onData[f]);  // toSoup's order
  result.reversed = orientOutward(result.surface);
  return result;
}

}  // namespace sdm
