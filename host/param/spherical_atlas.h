#pragma once
// A closed genus-0 surface together with a one-to-one map onto the unit sphere: points move on
// the sphere, where orientation is easy to keep, and are lifted back onto the surface through the
// face that contains them (the lift is linear in barycentric coordinates of the face's spherical
// triangle, taken in its plane).
#include <memory>
#include <span>
#include <vector>

#include <glm/mat3x2.hpp>
#include <glm/vec3.hpp>

#include "geometry/mesh_topology.h"
#include "geometry/triangle_scene.h"

namespace sdm {

/// A point of the surface named by its face and barycentric coordinates.
struct AtlasPoint {
  std::uint32_t face = 0;
  glm::dvec3 bary{1.0, 0.0, 0.0};
};

class SphericalAtlas {
 public:
  /// `sphere` must be a valid (every face positive) embedding of the surface.
  SphericalAtlas(std::span<const glm::vec3> surface, std::span<const glm::vec3> surfaceNormals,
                 std::span<const glm::uvec3> triangles, std::vector<glm::dvec3> sphere);

  /// The face of the spherical triangulation containing direction y, walking from `hint`.
  AtlasPoint locate(const glm::dvec3& y, std::uint32_t hint) const;
  /// The same without a hint (a ray query, then a walk).
  AtlasPoint locateAnywhere(const glm::dvec3& y) const;
  /// The surface point (and its interpolated unit normal) for an atlas point.
  glm::dvec3 lift(const AtlasPoint& p) const;
  glm::dvec3 liftNormal(const AtlasPoint& p) const;
  /// d lift / d chart, for moves y -> normalize(y + a t1 + b t2) from direction y in face p.face.
  glm::dmat3x2 liftJacobian(const glm::dvec3& y, std::uint32_t face, const glm::dvec3& t1, const glm::dvec3& t2) const;
  /// The sphere point of a surface point given by face and barycentric coordinates.
  glm::dvec3 toSphere(std::uint32_t face, const glm::dvec3& bary) const;

  std::span<const glm::dvec3> sphere() const { return sphere_; }
  std::span<const glm::uvec3> triangles() const { return triangles_; }
  /// Area ratio surface / sphere per face (how much the map shrinks each face).
  double areaRatio(std::uint32_t face) const { return areaRatio_[face]; }

 private:
  AtlasPoint baryOf(const glm::dvec3& y, std::uint32_t face) const;
  AtlasPoint walk(const glm::dvec3& y, std::uint32_t hint, int maxSteps, bool last) const;

  std::vector<glm::dvec3> surface_;
  std::vector<glm::dvec3> normals_;
  std::vector<glm::uvec3> triangles_;
  std::vector<glm::dvec3> sphere_;
  std::vector<double> areaRatio_;
  MeshTopology topology_;
  std::unique_ptr<TriangleScene> sphereScene_;
};

}  // namespace sdm
