#include "target/height_field.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <Eigen/Eigenvalues>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "core/tuning.h"
#include "target/cgal_surface.h"

namespace sdm {
namespace {

using Kernel2 = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel2>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel2, CGAL::Triangulation_data_structure_2<VertexBase>>;

// The axes of the points' spread, least first (unit, right-handed).
std::array<glm::dvec3, 3> spreadAxes(std::span<const glm::vec3> points) {
  glm::dvec3 mean(0.0);
  for (const glm::vec3& p : points) mean += glm::dvec3(p);
  mean /= double(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const glm::vec3& p : points) {
    const Eigen::Vector3d d(p.x - mean.x, p.y - mean.y, p.z - mean.z);
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  std::array<glm::dvec3, 3> axes;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d v = solver.eigenvectors().col(k);  // eigenvalues ascending
    axes[k] = glm::normalize(glm::dvec3(v.x(), v.y(), v.z()));
  }
  // up = first x second: the plane's triangles, counter-clockwise in (first, second), face up.
  axes[0] = glm::cross(axes[1], axes[2]);
  return axes;
}

}  // namespace

HeightField heightFieldOf(std::span<const glm::vec3> points, std::span<const glm::vec3> normals) {
  HeightField field;
  if (points.size() < 3) return field;
  const std::array<glm::dvec3, 3> axes = spreadAxes(points);
  field.up = axes[0], field.across[0] = axes[1], field.across[1] = axes[2];
  // Which side the scanner was on does not follow from the points: the side of the file's +z
  // (aerial scans are z-up), or of +y when the axis is nearer y (meshes are mostly y-up).
  const glm::dvec3 fileUp = std::abs(field.up.z) >= std::abs(field.up.y) ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  if (glm::dot(field.up, fileUp) < 0.0) field.up = -field.up, field.across[0] = -field.across[0];  // still right-handed
  std::size_t along = 0;
  for (const glm::vec3& n : normals) along += std::abs(glm::dot(glm::dvec3(n), field.up)) >= tuning::kHeightFieldNormalCosine;
  field.alongUpShare = normals.empty() ? 0.0 : double(along) / double(normals.size());
  return field;
}

TriangleSoup heightFieldSlab(std::span<const glm::vec3> points, const HeightField& field, double depth) {
  const glm::dvec3 upAxis = field.up, first = field.across[0], second = field.across[1];
  std::vector<std::pair<Kernel2::Point_2, std::uint32_t>> planar;
  planar.reserve(points.size());
  double lowest = std::numeric_limits<double>::infinity();
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const glm::dvec3 p(points[i]);
    planar.emplace_back(Kernel2::Point_2(glm::dot(p, first), glm::dot(p, second)), i);
    lowest = std::min(lowest, glm::dot(p, upAxis));
  }
  cgal::reseedCgalRandom();  // the insertion order's shuffle decides among cocircular points
  Delaunay triangulation(planar.begin(), planar.end());
  if (triangulation.dimension() < 2) return {};

  TriangleSoup slab;
  slab.positions.assign(points.begin(), points.end());
  for (auto f = triangulation.finite_faces_begin(); f != triangulation.finite_faces_end(); ++f)
    slab.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  // The border, counter-clockwise seen from above: the convex hull of the points over the plane.
  std::vector<std::uint32_t> border;
  Delaunay::Vertex_circulator around = triangulation.incident_vertices(triangulation.infinite_vertex()), done = around;
  do border.push_back(around->info());
  while (++around != done);
  double twiceArea = 0.0;  // of the border over the plane: positive when counter-clockwise
  for (std::size_t k = 0; k < border.size(); ++k) {
    const Kernel2::Point_2& a = planar[border[k]].first;
    const Kernel2::Point_2& b = planar[border[(k + 1) % border.size()]].first;
    twiceArea += a.x() * b.y() - b.x() * a.y();
  }
  if (twiceArea < 0.0) std::reverse(border.begin(), border.end());

  const double bottomHeight = lowest - depth;
  auto below = [&](std::uint32_t i) {
    const glm::dvec3 p(points[i]);
    return glm::vec3(p + (bottomHeight - glm::dot(p, upAxis)) * upAxis);
  };
  const std::uint32_t firstBottom = std::uint32_t(slab.positions.size());
  glm::dvec3 bottomCentre(0.0);
  for (std::uint32_t i : border) {
    slab.positions.push_back(below(i));
    bottomCentre += glm::dvec3(slab.positions.back());
  }
  const std::uint32_t centre = std::uint32_t(slab.positions.size());
  slab.positions.push_back(glm::vec3(bottomCentre / double(border.size())));
  for (std::uint32_t k = 0; k < border.size(); ++k) {
    const std::uint32_t next = (k + 1) % std::uint32_t(border.size());
    const std::uint32_t a = border[k], b = border[next], a0 = firstBottom + k, b0 = firstBottom + next;
    // The skirt, facing out of the border, and the bottom, facing down.
    slab.triangles.push_back({a, a0, b0});
    slab.triangles.push_back({a, b0, b});
    slab.triangles.push_back({centre, b0, a0});
  }
  // Points the plane sees twice (one above another) are not in the triangulation: drop them.
  std::vector<std::uint32_t> renumber(slab.positions.size(), std::numeric_limits<std::uint32_t>::max());
  TriangleSoup used;
  for (glm::uvec3& t : slab.triangles)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& to = renumber[t[k]];
      if (to == std::numeric_limits<std::uint32_t>::max()) to = std::uint32_t(used.positions.size()), used.positions.push_back(slab.positions[t[k]]);
      t[k] = to;
    }
  used.triangles = std::move(slab.triangles);
  canonicalOrder(used);
  return used;
}

std::vector<std::uint8_t> heightFieldDataLabels(const TriangleSoup& slab, const HeightField& field, double depth,
                                                double longestDataEdge) {
  double bottom = std::numeric_limits<double>::infinity();
  for (const glm::vec3& p : slab.positions) bottom = std::min(bottom, glm::dot(glm::dvec3(p), field.up));
  // The slab's own vertices lie on its bottom, `depth` below the lowest point.
  const auto madeBySlab = [&](std::uint32_t i) { return glm::dot(glm::dvec3(slab.positions[i]), field.up) < bottom + 0.5 * depth; };
  const double longestSquared = longestDataEdge * longestDataEdge;
  std::vector<std::uint8_t> labels(slab.triangles.size(), 0);
  for (std::size_t f = 0; f < slab.triangles.size(); ++f) {
    const glm::uvec3 t = slab.triangles[f];
    if (madeBySlab(t.x) || madeBySlab(t.y) || madeBySlab(t.z)) continue;
    double longest = 0.0;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 edge = glm::dvec3(slab.positions[t[k]]) - glm::dvec3(slab.positions[t[(k + 1) % 3]]);
      longest = std::max(longest, glm::dot(edge, edge));
    }
    labels[f] = longest <= longestSquared;
  }
  return labels;
}

}  // namespace sdm
