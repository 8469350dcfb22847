#include "fit/placement.h"

#include <glm/geometric.hpp>
#include <glm/gtx/norm.hpp>

#include <algorithm>
#include <cmath>

#include "core/tuning.h"
#include "geometry/triangle_geometry.h"
#include "geometry/triangle_scene.h"

namespace sdm {
namespace {

glm::vec3 boundsCentre(std::span<const glm::vec3> points) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  return 0.5f * (lo + hi);
}

// Area-weighted surface centroid and covariance: principal axes of the surface.
struct SurfaceMoments {
  glm::dvec3 centroid{0.0};
  glm::dmat3 covariance{0.0};
};

SurfaceMoments surfaceMoments(std::span<const glm::vec3> p, std::span<const glm::uvec3> triangles) {
  SurfaceMoments m;
  double total = 0.0;
  for (const glm::uvec3& t : triangles) {
    const double a = triangleArea(p[t.x], p[t.y], p[t.z]);
    m.centroid += a * glm::dvec3(p[t.x] + p[t.y] + p[t.z]) / 3.0;
    total += a;
  }
  m.centroid /= std::max(total, 1e-300);
  for (const glm::uvec3& t : triangles) {
    const double a = triangleArea(p[t.x], p[t.y], p[t.z]);
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 d = glm::dvec3(p[t[k]]) - m.centroid;
      m.covariance += (a / 3.0) * glm::outerProduct(d, d);
    }
  }
  m.covariance /= std::max(total, 1e-300);
  return m;
}

// Eigenvectors of a symmetric 3x3 matrix by Jacobi rotations, sorted by decreasing eigenvalue.
glm::dmat3 principalAxes(glm::dmat3 a, glm::dvec3& values) {
  glm::dmat3 v(1.0);
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) off += a[i][j] * a[i][j];
    if (off < 1e-30) break;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (std::fabs(a[p][q]) < 1e-300) continue;
        const double theta = 0.5 * std::atan2(2.0 * a[p][q], a[q][q] - a[p][p]);
        const double c = std::cos(theta), s = std::sin(theta);
        glm::dmat3 r(1.0);
        r[p][p] = c, r[q][q] = c, r[q][p] = s, r[p][q] = -s;
        a = glm::transpose(r) * a * r;
        v = v * r;
      }
  }
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int i, int j) { return a[i][i] > a[j][j]; });
  glm::dmat3 sorted;
  for (int k = 0; k < 3; ++k) sorted[k] = v[order[k]], values[k] = a[order[k]][order[k]];
  if (glm::determinant(sorted) < 0.0) sorted[2] = -sorted[2];  // a rotation, not a reflection
  return sorted;
}

// A similarity applied to an analytic surface: queries go to the canonical shape and back.
class PlacedSurface final : public AnalyticSurface {
 public:
  PlacedSurface(std::unique_ptr<AnalyticSurface> inner, const Similarity& s) : inner_(std::move(inner)), s_(s) {}
  SurfacePoint closestPoint(const glm::vec3& query) const override {
    const SurfacePoint local = inner_->closestPoint(toLocal(query));
    return {s_.apply(local.point), s_.applyToNormal(local.normal)};
  }
  float signedDistance(const glm::vec3& query) const override { return s_.scale * inner_->signedDistance(toLocal(query)); }

 private:
  glm::vec3 toLocal(const glm::vec3& q) const { return glm::transpose(s_.rotation) * (q - s_.translation) / s_.scale; }
  std::unique_ptr<AnalyticSurface> inner_;
  Similarity s_;
};

}  // namespace

Similarity encloseTarget(std::span<const glm::vec3> templatePositions, std::span<const glm::uvec3> templateTriangles,
                         std::span<const glm::vec3> targetPoints, float margin) {
  const glm::vec3 templateCentre = boundsCentre(templatePositions);
  const glm::vec3 targetCentre = boundsCentre(targetPoints);
  std::vector<glm::vec3> centred(templatePositions.size());
  for (std::size_t i = 0; i < centred.size(); ++i) centred[i] = templatePositions[i] - templateCentre;
  const TriangleScene scene(centred, templateTriangles);
  // For each target point, how far the template reaches in its direction (first hit from the
  // centre); the scale must carry that reach past the point.
  double needed = 0.0, fallback = 0.0;
  double templateRadius = 0.0;
  for (const glm::vec3& p : centred) templateRadius = std::max(templateRadius, double(glm::length(p)));
  const std::size_t stride = std::max<std::size_t>(1, targetPoints.size() / tuning::kEnclosingRayPoints);
  for (std::size_t i = 0; i < targetPoints.size(); i += stride) {
    const glm::vec3 d = targetPoints[i] - targetCentre;
    const float distance = glm::length(d);
    fallback = std::max(fallback, double(distance));
    if (!(distance > 0.0f)) continue;
    const RayHit hit = scene.intersect(glm::vec3(0.0f), d / distance, 0.0f, std::numeric_limits<float>::infinity());
    const double reach = hit.valid ? double(hit.t) : templateRadius;
    needed = std::max(needed, double(distance) / std::max(reach, 1e-30));
  }
  Similarity s;
  s.scale = float(margin * (needed > 0.0 ? needed : fallback / std::max(templateRadius, 1e-30)));
  s.translation = targetCentre - s.scale * templateCentre;
  return s;
}

PlacedPrimitive placePrimitiveInside(const PrimitiveSpec& spec, std::span<const glm::vec3> templatePositions,
                                     std::span<const glm::uvec3> templateTriangles, float fraction) {
  const SurfaceMoments moments = surfaceMoments(templatePositions, templateTriangles);
  glm::dvec3 variance;
  const glm::dmat3 axes = principalAxes(moments.covariance, variance);
  // Mean distance of the surface from the centroid, from its axes and from its principal axis.
  double meanRadius = 0.0, meanAxial = 0.0;
  std::vector<double> along(templatePositions.size());
  for (std::size_t i = 0; i < templatePositions.size(); ++i) {
    const glm::dvec3 d = glm::dvec3(templatePositions[i]) - moments.centroid;
    meanRadius += glm::length(d);
    along[i] = glm::dot(d, axes[0]);
    meanAxial += glm::length(d - along[i] * axes[0]);
  }
  meanRadius /= double(std::max<std::size_t>(templatePositions.size(), 1));
  meanAxial /= double(std::max<std::size_t>(templatePositions.size(), 1));
  const auto [lo, hi] = std::minmax_element(along.begin(), along.end());

  PlacedPrimitive placed;
  placed.spec = spec;
  placed.spec.center = glm::vec3(0.0f);
  // The canonical primitives run along z (cylinder, capsule) or x (quadruped); turn their long
  // axis onto the template's.
  glm::dmat3 rotation(axes[1], axes[2], axes[0]);  // z -> principal axis
  const double f = fraction;
  const std::string& kind = spec.kind;
  if (kind == "sphere") {
    placed.spec.radius = float(f * meanRadius);
  } else if (kind == "cylinder" || kind == "capsule") {
    placed.spec.radius = float(f * meanAxial);
    placed.spec.height = float(f * (*hi - *lo));
  } else if (kind == "ellipsoid" || kind == "box") {
    rotation = axes;
    const glm::vec3 extent(float(2.0 * std::sqrt(3.0 * variance.x)), float(2.0 * std::sqrt(3.0 * variance.y)),
                           float(2.0 * std::sqrt(3.0 * variance.z)));
    if (kind == "ellipsoid") placed.spec.radii = float(f) * 0.5f * extent;
    else placed.spec.size = float(f) * extent;
  } else {
    // Shaped targets (humanoid, quadruped) keep their own orientation and proportions: only the
    // size follows the template, and the user aligns the template as the shape stands.
    rotation = glm::dmat3(1.0);
    const Mesh canonical = makePrimitive(placed.spec);
    double canonicalRadius = 0.0;
    glm::dvec3 canonicalCentre(0.0);
    for (const glm::vec3& p : canonical.positions) canonicalCentre += glm::dvec3(p);
    canonicalCentre /= double(std::max<std::size_t>(canonical.positions.size(), 1));
    for (const glm::vec3& p : canonical.positions) canonicalRadius += glm::length(glm::dvec3(p) - canonicalCentre);
    canonicalRadius /= double(std::max<std::size_t>(canonical.positions.size(), 1));
    placed.placement.scale = float(meanRadius / std::max(canonicalRadius, 1e-30));
    placed.placement.translation = glm::vec3(moments.centroid - double(placed.placement.scale) * canonicalCentre);
    return placed;
  }
  placed.placement.rotation = glm::mat3(rotation);
  placed.placement.translation = glm::vec3(moments.centroid);
  return placed;
}

Mesh placedPrimitiveMesh(const PlacedPrimitive& primitive) {
  Mesh mesh = makePrimitive(primitive.spec);
  for (glm::vec3& p : mesh.positions) p = primitive.placement.apply(p);
  for (glm::vec3& n : mesh.normals) n = primitive.placement.applyToNormal(n);
  return mesh;
}

std::unique_ptr<AnalyticSurface> placedPrimitiveSurface(const PlacedPrimitive& primitive) {
  auto inner = makeAnalyticSurface(primitive.spec);
  if (!inner) return nullptr;
  return std::make_unique<PlacedSurface>(std::move(inner), primitive.placement);
}

}  // namespace sdm
