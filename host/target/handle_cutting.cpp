#include "target/handle_cutting.h"

#include <CGAL/Curves_on_surface_topology.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <glm/geometric.hpp>

#include <map>

#include "core/tuning.h"
#include "target/cgal_surface.h"

namespace sdm {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using cgal::SurfaceMesh;
using Vertex = SurfaceMesh::Vertex_index;
using Halfedge = SurfaceMesh::Halfedge_index;

using OnDataMap = SurfaceMesh::Property_map<SurfaceMesh::Face_index, std::uint8_t>;

// The soup as a mesh whose faces carry their on-data labels (faces keep the soup's order).
SurfaceMesh toMesh(const TriangleSoup& soup, std::span<const std::uint8_t> labels) {
  std::vector<cgal::Point> points;
  std::vector<cgal::Polygon> polygons;
  cgal::toCgalSoup(soup, points, polygons);
  SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  OnDataMap onData = mesh.add_property_map<SurfaceMesh::Face_index, std::uint8_t>("f:on_data", 0).first;
  std::size_t i = 0;
  for (SurfaceMesh::Face_index f : mesh.faces()) onData[f] = labels.empty() ? 1 : labels[i++];
  return mesh;
}

std::vector<std::uint8_t> labelsOf(const SurfaceMesh& mesh) {
  const OnDataMap onData = mesh.property_map<SurfaceMesh::Face_index, std::uint8_t>("f:on_data").first;
  std::vector<std::uint8_t> labels;
  for (SurfaceMesh::Face_index f : mesh.faces()) labels.push_back(onData[f]);
  return labels;
}

// The cycle's vertices in order, from its unordered edges (each vertex of a simple cycle has two).
std::vector<Vertex> orderedCycle(const SurfaceMesh& mesh, const std::vector<Halfedge>& edges) {
  std::map<std::uint32_t, std::vector<std::uint32_t>> next;
  for (Halfedge h : edges) {
    const std::uint32_t a = mesh.source(h).idx(), b = mesh.target(h).idx();
    next[a].push_back(b);
    next[b].push_back(a);
  }
  for (const auto& [v, around] : next)
    if (around.size() != 2) return {};  // not a simple cycle
  std::vector<Vertex> cycle{Vertex(next.begin()->first)};
  std::uint32_t previous = next.begin()->first, current = next.begin()->second[0];
  while (current != cycle.front().idx()) {
    cycle.push_back(Vertex(current));
    const auto& around = next[current];
    const std::uint32_t following = around[0] == previous ? around[1] : around[0];
    previous = current, current = following;
    if (cycle.size() > edges.size()) return {};
  }
  return cycle.size() == edges.size() ? cycle : std::vector<Vertex>{};
}

// Cuts the surface open along the cycle: each cycle vertex gets a copy, used by the faces on the
// cycle's left (swept counter-clockwise around the vertex from the edge to the next cycle vertex
// to the edge to the previous one). Returns the cut surface as a soup.
TriangleSoup cutAlong(const SurfaceMesh& mesh, const std::vector<Vertex>& cycle) {
  TriangleSoup soup = cgal::toSoup(mesh);  // toSoup numbers vertices in iteration order
  std::vector<std::uint32_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  std::uint32_t n = 0;
  for (Vertex v : mesh.vertices()) index[v.idx()] = n++;
  std::vector<std::uint32_t> faceIndex(mesh.number_of_faces() + mesh.number_of_removed_faces(), 0);
  std::uint32_t f = 0;
  for (SurfaceMesh::Face_index face : mesh.faces()) faceIndex[face.idx()] = f++;
  const std::size_t k = cycle.size();
  for (std::size_t i = 0; i < k; ++i) {
    const Vertex v = cycle[i], following = cycle[(i + 1) % k], preceding = cycle[(i + k - 1) % k];
    const std::uint32_t copy = std::uint32_t(soup.positions.size());
    soup.positions.push_back(soup.positions[index[v.idx()]]);
    Halfedge h = CGAL::halfedge(v, following, mesh).first;  // from v to `following`
    const std::size_t degree = mesh.degree(v);
    for (std::size_t turn = 0; mesh.target(h) != preceding && turn < degree; ++turn) {
      glm::uvec3& t = soup.triangles[faceIndex[mesh.face(h).idx()]];
      for (int c = 0; c < 3; ++c)
        if (t[c] == index[v.idx()]) t[c] = copy;
      h = mesh.opposite(mesh.prev(h));
    }
  }
  return soup;
}

std::size_t componentsOf(SurfaceMesh& mesh) {
  auto [component, created] = mesh.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:component", 0);
  const std::size_t count = PMP::connected_components(mesh, component);
  mesh.remove_property_map(component);
  return count;
}

long long genusOf(const SurfaceMesh& mesh) {
  const long long chi = (long long)mesh.number_of_vertices() - (long long)mesh.number_of_edges() +
                        (long long)mesh.number_of_faces();
  return (2 - chi) / 2;
}

}  // namespace

HandleCuts cutHandles(const TriangleSoup& closed, long long genus, std::span<const std::uint8_t> onData) {
  HandleCuts result;
  result.genusBefore = genus;
  SurfaceMesh mesh = toMesh(closed, onData);
  for (long long round = 0; round < genus; ++round) {
    CGAL::Surface_mesh_topology::Curves_on_surface_topology<SurfaceMesh> topology(mesh);
    const CGAL::Surface_mesh_topology::Euclidean_length_weight_functor<SurfaceMesh> length(mesh);
    // The shortest cycle through each of evenly spread base points; the shortest of those. The
    // search through every vertex is exact but takes minutes on a few thousand vertices.
    std::vector<Halfedge> edges;
    double cycleLength = std::numeric_limits<double>::infinity();
    const std::size_t stride = std::max<std::size_t>(1, mesh.number_of_vertices() / tuning::kHandleCutBasePoints);
    std::size_t i = 0;
    for (Vertex v : mesh.vertices()) {
      if (i++ % stride != 0) continue;
      const auto path = topology.compute_shortest_non_contractible_cycle_with_base_point(mesh.halfedge(v), length);
      double total = 0.0;
      for (std::size_t k = 0; k < path.length(); ++k) total += length(path[k]);
      if (path.length() == 0 || total >= cycleLength) continue;
      cycleLength = total;
      edges.clear();
      for (std::size_t k = 0; k < path.length(); ++k) edges.push_back(path[k]);
    }
    const std::vector<Vertex> cycle = orderedCycle(mesh, edges);
    if (cycle.size() < 3) return result;
    SurfaceMesh cut = toMesh(cutAlong(mesh, cycle), labelsOf(mesh));
    std::vector<Halfedge> sides;
    PMP::extract_boundary_cycles(cut, std::back_inserter(sides));
    if (sides.size() != 2) return result;  // the cycle separated the surface, or the cut failed
    for (Halfedge side : sides) {
      std::vector<SurfaceMesh::Face_index> patch;
      std::vector<Vertex> added;
      PMP::triangulate_refine_and_fair_hole(cut, side, std::back_inserter(patch), std::back_inserter(added));
      if (patch.empty()) return result;
      result.verticesAdded += added.size();
      for (SurfaceMesh::Face_index f : patch) result.areaAdded += PMP::face_area(f, cut);
    }
    // A cycle that separates the surface also leaves two boundaries, and the same Euler
    // characteristic once closed: only one piece means a handle was cut.
    if (!CGAL::is_closed(cut) || componentsOf(cut) != 1 || genusOf(cut) != genusOf(mesh) - 1) return result;
    mesh = std::move(cut);
    ++result.cuts;
    result.longestCut = std::max(result.longestCut, cycleLength);
  }
  result.genusZero = genusOf(mesh) == 0;
  result.surface = cgal::toSoup(mesh);
  result.onData = labelsOf(mesh);
  return result;
}

}  // namespace sdm
