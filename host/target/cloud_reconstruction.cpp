#include "target/cloud_reconstruction.h"

#include <CGAL/compute_average_spacing.h>
#include <CGAL/exceptions.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Poisson_reconstruction_function.h>
#include <CGAL/Reconstruction_triangulation_3.h>
#include <CGAL/Robust_weighted_circumcenter_filtered_traits_3.h>
#include <CGAL/Surface_mesh_complex_2_in_triangulation_3.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/make_surface_mesh.h>
#include <CGAL/property_map.h>
#include <CGAL/remove_outliers.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>
#include <type_traits>

#include "core/tuning.h"
#include "target/cgal_surface.h"
#include "target/cgal_time_stamps.h"

// Poisson_reconstruction_function builds its triangulation from fixed CGAL bases, without time
// stamps; its vertices and cells get stamps from a table instead, so that its refinement (which
// orders cells by handle) does not depend on where they are allocated. The types are spelled as
// the class spells them (CGAL 5.5), before anything instantiates their containers.
namespace sdm::poisson_types {
using Traits = CGAL::Reconstruction_triangulation_default_geom_traits_3<
    CGAL::Robust_circumcenter_filtered_traits_3<sdm::cgal::Kernel>>;
using Tds = CGAL::Triangulation_data_structure_3<
    CGAL::Reconstruction_vertex_base_3<Traits>,
    CGAL::Delaunay_triangulation_cell_base_3<Traits, CGAL::Triangulation_cell_base_with_info_3<int, Traits>>>;
using Vertex = CGAL::Reconstruction_vertex_base_3<Traits>::Rebind_TDS<Tds>::Other;
using Cell = CGAL::Delaunay_triangulation_cell_base_3<
    Traits, CGAL::Triangulation_cell_base_with_info_3<int, Traits>>::Rebind_TDS<Tds>::Other;
}  // namespace sdm::poisson_types

template <>
struct CGAL::Time_stamper_impl<sdm::poisson_types::Vertex> : sdm::cgal::TableTimeStamper<sdm::poisson_types::Vertex> {};
template <>
struct CGAL::Time_stamper_impl<sdm::poisson_types::Cell> : sdm::cgal::TableTimeStamper<sdm::poisson_types::Cell> {};

namespace sdm {
namespace {

// A point, its normal and its index in the caller's cloud, so that CGAL's reordering algorithms
// can say which points they kept.
using Entry = std::tuple<cgal::Point, cgal::Vector, std::uint32_t>;
using PointMap = CGAL::Nth_of_tuple_property_map<0, Entry>;
using NormalMap = CGAL::Nth_of_tuple_property_map<1, Entry>;

std::vector<Entry> entries(std::span<const glm::vec3> points) {
  std::vector<Entry> result;
  result.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    result.emplace_back(cgal::toPoint(points[i]), cgal::Vector(0, 0, 0), std::uint32_t(i));
  return result;
}

// The surface mesher's triangulation (CGAL's default one), with time-stamped handles.
using MesherTraits = CGAL::Robust_circumcenter_traits_3<cgal::Kernel>;
using MesherVertex = cgal::WithTimeStamp<CGAL::Surface_mesh_vertex_base_3<MesherTraits>>;
using MesherCell = cgal::WithTimeStamp<
    CGAL::Delaunay_triangulation_cell_base_with_circumcenter_3<MesherTraits, CGAL::Surface_mesh_cell_base_3<MesherTraits>>>;
using MesherTriangulation =
    CGAL::Delaunay_triangulation_3<MesherTraits, CGAL::Triangulation_data_structure_3<MesherVertex, MesherCell>>;
using PoissonFunction = CGAL::Poisson_reconstruction_function<cgal::Kernel>;

// CGAL's poisson_surface_reconstruction_delaunay(), step for step, on the time-stamped
// triangulation: the implicit function, then its zero set meshed inside a sphere of
// tuning::kPoissonSphereRadii data radii, with the criteria scaled by the spacing.
bool meshPoissonSurface(const std::vector<Entry>& cloud, double spacing, cgal::SurfaceMesh& surface) {
  static_assert(std::is_same_v<PoissonFunction::Triangulation::Triangulation_data_structure, poisson_types::Tds>,
                "Poisson_reconstruction_function's triangulation is not the one given time stamps");
  static_assert(std::is_same_v<poisson_types::Tds::Vertex, poisson_types::Vertex> &&
                std::is_same_v<poisson_types::Tds::Cell, poisson_types::Cell>);
  cgal::TableTimeStamper<poisson_types::Vertex>::reset();
  cgal::TableTimeStamper<poisson_types::Cell>::reset();
  PoissonFunction function(cloud.begin(), cloud.end(), PointMap(), NormalMap());
  if (!function.compute_implicit_function()) return false;
  const double radius = tuning::kPoissonSphereRadii * std::sqrt(function.bounding_sphere().squared_radius());
  const double dichotomyError = tuning::kPoissonBisectionFraction * tuning::kPoissonDistanceSpacings * spacing;
  const CGAL::Implicit_surface_3<cgal::Kernel, PoissonFunction> implicit(
      function, cgal::Kernel::Sphere_3(function.get_inner_point(), radius * radius), dichotomyError / radius);
  const CGAL::Surface_mesh_default_criteria_3<MesherTriangulation> criteria(
      tuning::kPoissonAngleDegrees, tuning::kPoissonRadiusSpacings * spacing, tuning::kPoissonDistanceSpacings * spacing);
  MesherTriangulation triangulation;
  CGAL::Surface_mesh_complex_2_in_triangulation_3<MesherTriangulation> complex(triangulation);
  try {
    CGAL::make_surface_mesh(complex, implicit, criteria, CGAL::Manifold_with_boundary_tag());
  } catch (const CGAL::Failure_exception&) {
    // The mesher meets a point it already inserted on some ill-conditioned implicit functions
    // (b9.ply with its normals oriented): no surface, and the caller tries another way.
    return false;
  }
  if (triangulation.number_of_vertices() == 0) return false;
  CGAL::facets_in_complex_2_to_triangle_mesh(complex, surface);
  return true;
}

}  // namespace

double averageSpacing(std::span<const glm::vec3> points) {
  const std::vector<Entry> cloud = entries(points);
  // Sequential: the mean of a parallel sum would depend on how the points are split among threads.
  return CGAL::compute_average_spacing<CGAL::Sequential_tag>(
      cloud, tuning::kSpacingNeighbours, CGAL::parameters::point_map(PointMap()));
}

std::vector<std::uint32_t> inlierIndices(std::span<const glm::vec3> points, double maxSpacings) {
  std::vector<Entry> cloud = entries(points);
  const double spacing = averageSpacing(points);
  const auto firstOutlier = CGAL::remove_outliers<CGAL::Parallel_if_available_tag>(
      cloud, tuning::kOutlierNeighbours,
      CGAL::parameters::point_map(PointMap()).threshold_percent(100.0).threshold_distance(maxSpacings * spacing));
  std::vector<std::uint32_t> kept;
  for (auto it = cloud.begin(); it != firstOutlier; ++it) kept.push_back(std::get<2>(*it));
  std::sort(kept.begin(), kept.end());
  return kept;
}

std::vector<glm::vec3> smoothPoints(std::span<const glm::vec3> points) {
  std::vector<Entry> cloud = entries(points);
  CGAL::jet_smooth_point_set<CGAL::Parallel_if_available_tag>(cloud, tuning::kNormalNeighbours,
                                                              CGAL::parameters::point_map(PointMap()));
  std::vector<glm::vec3> smoothed(points.size());
  for (const Entry& e : cloud) smoothed[std::get<2>(e)] = cgal::toVec(std::get<0>(e));
  return smoothed;
}

EstimatedNormals estimateNormals(std::span<const glm::vec3> points) {
  std::vector<Entry> cloud = entries(points);
  const auto parameters = CGAL::parameters::point_map(PointMap()).normal_map(NormalMap());
  CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(cloud, tuning::kNormalNeighbours, parameters);
  // The spanning tree orients the neighbour graph's piece that holds the highest point, from
  // there; it runs again on what it left, until every piece is oriented from its own highest
  // point, up to tuning::kMaxOrientedPieces pieces. The pieces are reported, largest first.
  EstimatedNormals result;
  auto first = cloud.begin();
  while (first != cloud.end() && result.pieces.size() < tuning::kMaxOrientedPieces) {
    std::vector<Entry> rest(first, cloud.end());
    const auto firstUnoriented = CGAL::mst_orient_normals(rest, tuning::kNormalNeighbours, parameters);
    const std::size_t oriented = std::size_t(std::distance(rest.begin(), firstUnoriented));
    if (oriented == 0) break;
    std::copy(rest.begin(), rest.end(), first);
    result.pieces.push_back(oriented);
    first += std::ptrdiff_t(oriented);
  }
  result.unoriented = std::size_t(std::distance(first, cloud.end()));
  std::sort(result.pieces.begin(), result.pieces.end(), std::greater<>());
  result.normals.resize(points.size());
  for (const Entry& e : cloud) {
    const cgal::Vector n = std::get<1>(e);
    const double length = std::sqrt(n.squared_length());
    result.normals[std::get<2>(e)] = length > 0.0 ? glm::vec3(float(n.x() / length), float(n.y() / length), float(n.z() / length))
                                                  : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return result;
}

TriangleSoup poissonSurface(std::span<const glm::vec3> points, std::span<const glm::vec3> normals, double spacing) {
  std::vector<Entry> cloud = entries(points);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    std::get<1>(cloud[i]) = cgal::Vector(normals[i].x, normals[i].y, normals[i].z);
  cgal::SurfaceMesh surface;
  cgal::reseedCgalRandom();
  if (!meshPoissonSurface(cloud, spacing, surface)) return {};
  TriangleSoup result = cgal::toSoup(surface);
  canonicalOrder(result);
  return result;
}

}  // namespace sdm
