#pragma once
// The surface a template is fitted onto: a closed triangle mesh (possibly the tessellation of a
// primitive with an exact closed form), or a point cloud with normals. It answers the three
// questions the fitter asks: where is the closest surface point (globally, or locally from where a
// vertex last was), what is the outward normal there, and which control points represent it.
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "geometry/mesh_topology.h"
#include "geometry/point_grid.h"
#include "geometry/surface_walker.h"
#include "geometry/triangle_scene.h"
#include "primitives/primitives.h"

namespace sdm {

/// A point on the target with its outward unit normal; `face` is the target face (mesh targets)
/// or the nearest sample (point clouds), used as the hint for the next local query.
struct TargetPoint {
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  std::uint32_t face = 0;
  glm::vec3 bary{1.0f, 0.0f, 0.0f};  // in `face` (mesh targets)
  float distance = 0.0f;  // from the query
};

/// The paper's control points: samples of the target with known outward normals, and the
/// surface area each stands for (so that "uniform" selection is uniform per area).
struct ControlPoints {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<float> areas;
  std::vector<std::uint32_t> faces;  // target face under each point (mesh targets)
  std::size_t size() const { return positions.size(); }
};

class TargetSurface {
 public:
  /// A closed triangle mesh (validated by the caller). `exact`, when given, refines every query to
  /// the primitive's closed form. `controlPointCount` > 0 resamples the surface uniformly by area
  /// (deterministic in `seed`) instead of using the vertices as control points.
  TargetSurface(std::vector<glm::vec3> positions, std::vector<glm::uvec3> triangles,
                std::unique_ptr<AnalyticSurface> exact = nullptr, std::size_t controlPointCount = 0,
                std::uint64_t seed = 1);
  /// An open triangle mesh (a prepared target's data: holes, borders, several pieces): closest
  /// points, normals and control points as for a closed one; project() searches globally.
  struct Open {};
  TargetSurface(Open, std::vector<glm::vec3> positions, std::vector<glm::uvec3> triangles);
  /// A point cloud with outward normals (the points are the control points). `spacing` is the
  /// points' average spacing, when known; 0 estimates it from the bounding box.
  TargetSurface(std::vector<glm::vec3> points, std::vector<glm::vec3> normals, double spacing = 0.0);

  bool isPointCloud() const { return triangles_.empty(); }
  bool isExact() const { return exact_ != nullptr; }
  const ControlPoints& controlPoints() const { return control_; }

  /// Closest surface point to `query`, searching the whole target.
  TargetPoint closest(const glm::vec3& query) const;
  /// The least distance from query to the given faces (infinite for none): an upper bound of its
  /// distance to the target that needs no search. With `enough` > 0 it stops at the first face
  /// nearer than that (for a caller that only asks whether one is).
  float distanceToFaces(const glm::vec3& query, std::span<const std::uint32_t> faces, float enough = 0.0f) const;
  /// closest(query), the search bounded by the distance to `nearFaces` (faces the query is known
  /// to lie near): the same point, found with fewer visits.
  TargetPoint closestNear(const glm::vec3& query, std::span<const std::uint32_t> nearFaces) const;
  /// Closest surface point found by walking from `hint` (a TargetPoint::face of a nearby earlier
  /// query). Cheaper than closest() and stays on the same sheet of a thin part.
  TargetPoint project(const glm::vec3& query, std::uint32_t hint) const;

  std::span<const glm::vec3> positions() const { return positions_; }
  std::span<const glm::uvec3> triangles() const { return triangles_; }
  std::span<const glm::vec3> vertexNormals() const { return vertexNormals_; }
  const TriangleScene& scene() const { return *scene_; }

  float area() const { return area_; }
  float diagonal() const { return diagonal_; }
  glm::vec3 centre() const { return 0.5f * (boundsMin_ + boundsMax_); }
  glm::vec3 boundsMin() const { return boundsMin_; }
  glm::vec3 boundsMax() const { return boundsMax_; }
  /// Mean edge length of the target mesh (or mean sample spacing of a point cloud).
  float meanEdgeLength() const { return meanEdge_; }
  /// Mean distance between neighbouring control points (the paper's 1-ring distance, for tau).
  float meanControlSpacing() const { return meanSpacing_; }

 private:
  TargetPoint fromHit(const glm::vec3& query, std::uint32_t face, const glm::vec3& bary, const glm::vec3& point) const;
  TargetPoint pointCloudQuery(const glm::vec3& query) const;
  void computeBounds();

  std::vector<glm::vec3> positions_;
  std::vector<glm::uvec3> triangles_;
  std::vector<glm::vec3> vertexNormals_;
  std::unique_ptr<AnalyticSurface> exact_;
  std::unique_ptr<TriangleScene> scene_;
  std::unique_ptr<MeshTopology> topology_;
  std::unique_ptr<SurfaceWalker> walker_;
  PointGrid cloudGrid_;  // point clouds only
  ControlPoints control_;
  glm::vec3 boundsMin_{0.0f}, boundsMax_{0.0f};
  float area_ = 0.0f, diagonal_ = 0.0f, meanEdge_ = 0.0f, meanSpacing_ = 0.0f;
};

}  // namespace sdm
