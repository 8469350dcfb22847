#include "target/surface_closing.h"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <algorithm>
#include <optional>

#include "target/cgal_surface.h"

namespace sdm {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using cgal::SurfaceMesh;

std::optional<SurfaceMesh> toMesh(const TriangleSoup& soup) {
  std::vector<cgal::Point> points;
  std::vector<cgal::Polygon> polygons;
  cgal::toCgalSoup(soup, points, polygons);
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return std::nullopt;
  SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return mesh;
}

// Closes every boundary cycle of one piece; counts into `totals`.
ClosedPiece closePiece(const TriangleSoup& piece, ClosedPieces& totals) {
  ClosedPiece result;
  result.dataArea = soupArea(piece);
  std::optional<SurfaceMesh> built = toMesh(piece);
  if (!built) return result;
  SurfaceMesh& mesh = *built;
  auto onData = mesh.add_property_map<SurfaceMesh::Face_index, std::uint8_t>("f:on_data", 0).first;
  for (SurfaceMesh::Face_index f : mesh.faces()) onData[f] = 1;  // the patches' faces keep the default 0
  std::vector<SurfaceMesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(cycles));
  totals.holes += cycles.size();
  for (SurfaceMesh::Halfedge_index h : cycles) {
    std::vector<SurfaceMesh::Face_index> patch;
    std::vector<SurfaceMesh::Vertex_index> added;
    PMP::triangulate_refine_and_fair_hole(mesh, h, std::back_inserter(patch), std::back_inserter(added));
    if (patch.empty()) continue;  // no triangulation found: the piece stays open
    ++totals.holesClosed;
    totals.holeVerticesAdded += added.size();
    for (SurfaceMesh::Face_index f : patch) totals.areaAdded += PMP::face_area(f, mesh);
  }
  result.closed = CGAL::is_closed(mesh);
  if (!result.closed) return result;
  result.surface = cgal::toSoup(mesh);
  for (SurfaceMesh::Face_index f : mesh.faces()) result.onData.push_back(onData[f]);  // toSoup's order
  totals.turnedOutward += orientOutward(result.surface);
  return result;
}

}  // namespace

bool ClosedPieces::closed() const {
  return !pieces.empty() && std::all_of(pieces.begin(), pieces.end(), [](const ClosedPiece& p) { return p.closed; });
}

ClosedPieces closePieces(const TriangleSoup& oriented, double minAreaShare) {
  ClosedPieces result;
  std::optional<SurfaceMesh> built = toMesh(oriented);
  if (!built || built->number_of_faces() == 0) return result;
  // Edges that orienting split apart (a non-manifold edge becomes two borders) are joined again
  // wherever joining them keeps the surface manifold.
  result.bordersStitched = PMP::stitch_borders(*built);
  const TriangleSoup stitched = cgal::toSoup(*built);
  std::vector<TriangleSoup> pieces = splitPieces(stitched);
  result.components = pieces.size();
  const double total = soupArea(stitched);
  for (const TriangleSoup& piece : pieces) {
    const double area = soupArea(piece);
    if (area < minAreaShare * total && result.components > 1) {
      ++result.componentsDropped;
      result.areaDropped += area;
      continue;
    }
    result.pieces.push_back(closePiece(piece, result));
  }
  std::sort(result.pieces.begin(), result.pieces.end(),
            [](const ClosedPiece& a, const ClosedPiece& b) { return a.dataArea > b.dataArea; });
  return result;
}

}  // namespace sdm
