#pragma once
// CGAL types shared by the preparation stages that use CGAL (included by their .cpp files only:
// CGAL's headers are heavy, and its types never cross a module boundary).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>

#include "target/triangle_soup.h"

namespace sdm::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Polygon = std::vector<std::size_t>;

/// CGAL's default random generator (the surface mesher's initial points, ...) is seeded from the
/// clock; the preparation reseeds it before each use, so that the same target gives the same proxy.
inline void reseedCgalRandom() { CGAL::get_default_random() = CGAL::Random(1); }

inline Point toPoint(const glm::vec3& p) { return {p.x, p.y, p.z}; }
inline glm::vec3 toVec(const Point& p) { return {float(p.x()), float(p.y()), float(p.z())}; }

/// The soup as CGAL points and polygons.
inline void toCgalSoup(const TriangleSoup& soup, std::vector<Point>& points, std::vector<Polygon>& polygons) {
  points.clear();
  polygons.clear();
  points.reserve(soup.positions.size());
  for (const glm::vec3& p : soup.positions) points.push_back(toPoint(p));
  polygons.reserve(soup.triangles.size());
  for (const glm::uvec3& t : soup.triangles) polygons.push_back({t.x, t.y, t.z});
}

/// A triangle mesh's vertices and faces as a soup (vertices renumbered densely).
inline TriangleSoup toSoup(const SurfaceMesh& mesh) {
  TriangleSoup soup;
  std::vector<std::uint32_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  for (SurfaceMesh::Vertex_index v : mesh.vertices()) {
    index[v.idx()] = std::uint32_t(soup.positions.size());
    soup.positions.push_back(toVec(mesh.point(v)));
  }
  for (SurfaceMesh::Face_index f : mesh.faces()) {
    glm::uvec3 t;
    int k = 0;
    for (SurfaceMesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3) t[k] = index[v.idx()];
      ++k;
    }
    if (k == 3) soup.triangles.push_back(t);
  }
  return soup;
}

}  // namespace sdm::cgal
