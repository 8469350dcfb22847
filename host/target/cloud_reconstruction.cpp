#include "target/cloud_reconstruction.h"

#include <CGAL/compute_average_spacing.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/poisson_surface_reconstruction.h>
#include <CGAL/property_map.h>
#include <CGAL/remove_outliers.h>

#include <tuple>

#include "target/cgal_surface.h"
#include "target/preparation_constants.h"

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

}  // namespace

double averageSpacing(std::span<const glm::vec3> points) {
  const std::vector<Entry> cloud = entries(points);
  return CGAL::compute_average_spacing<CGAL::Parallel_if_available_tag>(
      cloud, kSpacingNeighbours, CGAL::parameters::point_map(PointMap()));
}

std::vector<std::uint32_t> inlierIndices(std::span<const glm::vec3> points, double maxSpacings) {
  std::vector<Entry> cloud = entries(points);
  const double spacing = CGAL::compute_average_spacing<CGAL::Parallel_if_available_tag>(
      cloud, kSpacingNeighbours, CGAL::parameters::point_map(PointMap()));
  const auto firstOutlier = CGAL::remove_outliers<CGAL::Parallel_if_available_tag>(
      cloud, kOutlierNeighbours,
      CGAL::parameters::point_map(PointMap()).threshold_percent(100.0).threshold_distance(maxSpacings * spacing));
  std::vector<std::uint32_t> kept;
  for (auto it = cloud.begin(); it != firstOutlier; ++it) kept.push_back(std::get<2>(*it));
  std::sort(kept.begin(), kept.end());
  return kept;
}

std::vector<glm::vec3> smoothPoints(std::span<const glm::vec3> points) {
  std::vector<Entry> cloud = entries(points);
  CGAL::jet_smooth_point_set<CGAL::Parallel_if_available_tag>(cloud, kNormalNeighbours,
                                                              CGAL::parameters::point_map(PointMap()));
  std::vector<glm::vec3> smoothed(points.size());
  for (const Entry& e : cloud) smoothed[std::get<2>(e)] = cgal::toVec(std::get<0>(e));
  return smoothed;
}

EstimatedNormals estimateNormals(std::span<const glm::vec3> points) {
  std::vector<Entry> cloud = entries(points);
  const auto parameters = CGAL::parameters::point_map(PointMap()).normal_map(NormalMap());
  CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(cloud, kNormalNeighbours, parameters);
  const auto firstUnoriented = CGAL::mst_orient_normals(cloud, kNormalNeighbours, parameters);
  EstimatedNormals result;
  result.normals.resize(points.size());
  result.oriented.assign(points.size(), 1);
  for (auto it = cloud.begin(); it != cloud.end(); ++it) {
    const cgal::Vector n = std::get<1>(*it);
    const double length = std::sqrt(n.squared_length());
    result.normals[std::get<2>(*it)] = length > 0.0 ? glm::vec3(float(n.x() / length), float(n.y() / length), float(n.z() / length))
                                                    : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  for (auto it = firstUnoriented; it != cloud.end(); ++it) result.oriented[std::get<2>(*it)] = 0, ++result.unoriented;
  return result;
}

TriangleSoup poissonSurface(std::span<const glm::vec3> points, std::span<const glm::vec3> normals, double spacing) {
  std::vector<Entry> cloud = entries(points);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    std::get<1>(cloud[i]) = cgal::Vector(normals[i].x, normals[i].y, normals[i].z);
  cgal::SurfaceMesh surface;
  const bool made = CGAL::poisson_surface_reconstruction_delaunay(cloud.begin(), cloud.end(), PointMap(), NormalMap(),
                                                                  surface, spacing, kPoissonAngleDegrees,
                                                                  kPoissonRadiusSpacings, kPoissonDistanceSpacings);
  if (!made) return {};
  return cgal::toSoup(surface);
}

}  // namespace sdm
