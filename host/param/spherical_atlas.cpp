#include "param/spherical_atlas.h"

#include "param/progressive_embedding.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <cmath>
#include <limits>

namespace sdm {
namespace {

using glm::dvec3;

double orientation(const dvec3& a, const dvec3& b, const dvec3& c) { return sphericalOrientation(a, b, c); }

}  // namespace

SphericalAtlas::SphericalAtlas(std::span<const glm::vec3> surface, std::span<const glm::vec3> surfaceNormals,
                               std::span<const glm::uvec3> triangles, std::vector<glm::dvec3> sphere)
    : surface_(surface.begin(), surface.end()), normals_(surfaceNormals.begin(), surfaceNormals.end()),
      triangles_(triangles.begin(), triangles.end()), sphere_(std::move(sphere)), areaRatio_(triangles.size()),
      topology_(surface.size(), triangles) {
  std::vector<glm::vec3> single(sphere_.begin(), sphere_.end());
  sphereScene_ = std::make_unique<TriangleScene>(single, triangles_);
  for (std::size_t f = 0; f < triangles_.size(); ++f) {
    const glm::uvec3 t = triangles_[f];
    const double a3 = glm::length(glm::cross(surface_[t.y] - surface_[t.x], surface_[t.z] - surface_[t.x]));
    const double a2 = glm::length(glm::cross(sphere_[t.y] - sphere_[t.x], sphere_[t.z] - sphere_[t.x]));
    areaRatio_[f] = a2 > 0.0 ? a3 / a2 : 1e30;
  }
}

AtlasPoint SphericalAtlas::baryOf(const dvec3& y, std::uint32_t face) const {
  const glm::uvec3 t = triangles_[face];
  const dvec3 a = sphere_[t.x], b = sphere_[t.y], c = sphere_[t.z];
  // Barycentric coordinates of the ray's hit with the triangle's plane: ratios of triple products.
  const double u = orientation(y, b, c), v = orientation(a, y, c), w = orientation(a, b, y);
  const double sum = u + v + w;
  AtlasPoint p;
  p.face = face;
  p.bary = sum != 0.0 ? dvec3(u, v, w) / sum : dvec3(1.0 / 3.0);
  return p;
}

AtlasPoint SphericalAtlas::locateAnywhere(const dvec3& y) const {
  const RayHit hit = sphereScene_->intersect(glm::vec3(0.0f), glm::vec3(y), 0.0f, 4.0f);
  // A ray through a crack of the float scene: start from the nearest face by closest point.
  const std::uint32_t start = hit.valid ? hit.face : sphereScene_->closestPoint(glm::vec3(y)).face;
  return walk(y, start, 512, true);
}

AtlasPoint SphericalAtlas::locate(const dvec3& y, std::uint32_t hint) const { return walk(y, hint, 64, false); }

AtlasPoint SphericalAtlas::walk(const dvec3& y, std::uint32_t hint, int maxSteps, bool last) const {
  std::uint32_t face = std::min<std::uint32_t>(hint, std::uint32_t(triangles_.size() - 1));
  std::uint32_t previous = UINT32_MAX;
  for (int step = 0; step < maxSteps; ++step) {
    const glm::uvec3 t = triangles_[face];
    // y is inside when it is on the left of all three edges (great-circle planes).
    int exit = -1;
    double worst = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double side = orientation(sphere_[t[k]], sphere_[t[(k + 1) % 3]], y);
      if (side < worst && topology_.faceAcross(face, k) != previous) worst = side, exit = k;
    }
    if (exit < 0) {
      // Inside, or only outside across the edge we came from (a degenerate tie): done.
      const AtlasPoint p = baryOf(y, face);
      if (p.bary.x >= -1e-12 && p.bary.y >= -1e-12 && p.bary.z >= -1e-12) return p;
      break;
    }
    previous = face;
    face = topology_.faceAcross(face, exit);
  }
  // Walks can circle on badly shaped triangulations; then start over from a ray query, and as a
  // last resort take the face reached (its barycentric coordinates are clamped).
  if (!last) return locateAnywhere(y);
  AtlasPoint p = baryOf(y, face);
  p.bary = glm::max(p.bary, dvec3(0.0));
  p.bary /= std::max(p.bary.x + p.bary.y + p.bary.z, 1e-300);
  return p;
}

dvec3 SphericalAtlas::lift(const AtlasPoint& p) const {
  const glm::uvec3 t = triangles_[p.face];
  return p.bary.x * surface_[t.x] + p.bary.y * surface_[t.y] + p.bary.z * surface_[t.z];
}

dvec3 SphericalAtlas::liftNormal(const AtlasPoint& p) const {
  const glm::uvec3 t = triangles_[p.face];
  const dvec3 n = p.bary.x * normals_[t.x] + p.bary.y * normals_[t.y] + p.bary.z * normals_[t.z];
  const double length = glm::length(n);
  if (length > 0.0) return n / length;
  return glm::normalize(glm::cross(surface_[t.y] - surface_[t.x], surface_[t.z] - surface_[t.x]));
}

glm::dmat3x2 SphericalAtlas::liftJacobian(const dvec3& y, std::uint32_t face, const dvec3& t1, const dvec3& t2) const {
  // z(y) = sum b_i(y) P_i with b_i = triple-product ratios; differentiate along t1 and t2.
  const glm::uvec3 t = triangles_[face];
  const dvec3 a = sphere_[t.x], b = sphere_[t.y], c = sphere_[t.z];
  auto zAt = [&](const dvec3& dir) {
    const double u = orientation(dir, b, c), v = orientation(a, dir, c), w = orientation(a, b, dir);
    const double sum = u + v + w;
    return (u * surface_[t.x] + v * surface_[t.y] + w * surface_[t.z]) / sum;
  };
  const double h = 1e-7;
  const dvec3 z0 = zAt(y);
  const dvec3 da = (zAt(y + h * t1) - z0) / h;
  const dvec3 db = (zAt(y + h * t2) - z0) / h;
  glm::dmat3x2 j;  // 3 columns of 2 rows: j[k] = (d z_k / da, d z_k / db)
  for (int k = 0; k < 3; ++k) j[k] = glm::dvec2(da[k], db[k]);
  return j;
}

dvec3 SphericalAtlas::toSphere(std::uint32_t face, const dvec3& bary) const {
  const glm::uvec3 t = triangles_[face];
  return glm::normalize(bary.x * sphere_[t.x] + bary.y * sphere_[t.y] + bary.z * sphere_[t.z]);
}

}  // namespace sdm
