#include "surface/target_surface.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/random.h"
#include "geometry/triangle_geometry.h"

namespace sdm {
namespace {

// Angle-weighted vertex normals: stable under uneven triangulation (Thurmer & Wuthrich).
std::vector<glm::vec3> angleWeightedNormals(std::span<const glm::vec3> p, std::span<const glm::uvec3> triangles) {
  std::vector<glm::dvec3> sum(p.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : triangles) {
    const glm::dvec3 n = glm::dvec3(triangleNormal(p[t.x], p[t.y], p[t.z]));
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 a = glm::dvec3(p[t[(k + 1) % 3]]) - glm::dvec3(p[t[k]]);
      const glm::dvec3 b = glm::dvec3(p[t[(k + 2) % 3]]) - glm::dvec3(p[t[k]]);
      const double la = glm::length(a), lb = glm::length(b);
      if (la <= 0.0 || lb <= 0.0) continue;
      sum[t[k]] += n * std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0));
    }
  }
  std::vector<glm::vec3> normals(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double length = glm::length(sum[i]);
    normals[i] = length > 0.0 ? glm::vec3(sum[i] / length) : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return normals;
}

}  // namespace

TargetSurface::TargetSurface(std::vector<glm::vec3> positions, std::vector<glm::uvec3> triangles,
                             std::unique_ptr<AnalyticSurface> exact, std::size_t controlPointCount, std::uint64_t seed)
    : positions_(std::move(positions)), triangles_(std::move(triangles)), exact_(std::move(exact)) {
  computeBounds();
  vertexNormals_ = angleWeightedNormals(positions_, triangles_);
  scene_ = std::make_unique<TriangleScene>(positions_, triangles_);
  topology_ = std::make_unique<MeshTopology>(positions_.size(), triangles_);
  walker_ = std::make_unique<SurfaceWalker>(positions_, triangles_, *topology_);

  std::vector<double> faceAreas(triangles_.size());
  std::vector<float> vertexAreas(positions_.size(), 0.0f);
  std::vector<std::uint32_t> vertexFace(positions_.size(), 0);
  double total = 0.0;
  for (std::uint32_t f = 0; f < triangles_.size(); ++f) {
    const glm::uvec3 t = triangles_[f];
    faceAreas[f] = triangleArea(positions_[t.x], positions_[t.y], positions_[t.z]);
    total += faceAreas[f];
    for (int k = 0; k < 3; ++k) vertexAreas[t[k]] += float(faceAreas[f] / 3.0), vertexFace[t[k]] = f;
  }
  area_ = float(total);
  double edgeSum = 0.0;
  for (const auto& [a, b] : topology_->edges()) edgeSum += glm::length(positions_[a] - positions_[b]);
  meanEdge_ = topology_->edges().empty() ? 0.0f : float(edgeSum / double(topology_->edges().size()));

  if (controlPointCount == 0) {
    // The paper's choice: the target's vertices are the control points.
    control_.positions = positions_;
    control_.normals = vertexNormals_;
    control_.areas = vertexAreas;
    control_.faces = vertexFace;
    meanSpacing_ = meanEdge_;
    if (exact_) {
      for (std::size_t i = 0; i < control_.size(); ++i) {
        const SurfacePoint s = exact_->closestPoint(control_.positions[i]);
        control_.positions[i] = s.point;
        control_.normals[i] = s.normal;
      }
    }
    return;
  }
  // Uniform samples by area: faces by roulette wheel, points uniform inside (sqrt trick).
  Random random(seed);
  WeightedSampler byArea(faceAreas);
  control_.positions.reserve(controlPointCount);
  for (std::size_t i = 0; i < controlPointCount; ++i) {
    const std::uint32_t f = byArea.draw(random);
    const glm::uvec3 t = triangles_[f];
    const double r1 = std::sqrt(random.uniform()), r2 = random.uniform();
    const glm::vec3 bary(float(1.0 - r1), float(r1 * (1.0 - r2)), float(r1 * r2));
    const glm::vec3 p = bary.x * positions_[t.x] + bary.y * positions_[t.y] + bary.z * positions_[t.z];
    const TargetPoint target = fromHit(p, f, bary, p);
    control_.positions.push_back(target.point);
    control_.normals.push_back(target.normal);
    control_.areas.push_back(area_ / float(controlPointCount));
    control_.faces.push_back(f);
  }
  // Spacing of a hexagonal arrangement of this density.
  meanSpacing_ = std::sqrt(2.0f * area_ / (std::sqrt(3.0f) * float(controlPointCount)));
}

TargetSurface::TargetSurface(Open, std::vector<glm::vec3> positions, std::vector<glm::uvec3> triangles)
    : positions_(std::move(positions)), triangles_(std::move(triangles)) {
  computeBounds();
  vertexNormals_ = angleWeightedNormals(positions_, triangles_);
  scene_ = std::make_unique<TriangleScene>(positions_, triangles_);
  std::vector<float> vertexAreas(positions_.size(), 0.0f);
  std::vector<std::uint32_t> vertexFace(positions_.size(), 0);
  double total = 0.0, edgeSum = 0.0;
  for (std::uint32_t f = 0; f < triangles_.size(); ++f) {
    const glm::uvec3 t = triangles_[f];
    const double area = triangleArea(positions_[t.x], positions_[t.y], positions_[t.z]);
    total += area;
    for (int k = 0; k < 3; ++k) {
      vertexAreas[t[k]] += float(area / 3.0), vertexFace[t[k]] = f;
      edgeSum += glm::length(positions_[t[k]] - positions_[t[(k + 1) % 3]]);  // interior edges twice, as often as border ones once
    }
  }
  area_ = float(total);
  meanEdge_ = triangles_.empty() ? 0.0f : float(edgeSum / (3.0 * double(triangles_.size())));
  meanSpacing_ = meanEdge_;
  control_.positions = positions_;
  control_.normals = vertexNormals_;
  control_.areas = vertexAreas;
  control_.faces = vertexFace;
}

TargetSurface::TargetSurface(std::vector<glm::vec3> points, std::vector<glm::vec3> normals, double spacing)
    : positions_(std::move(points)) {
  computeBounds();
  vertexNormals_ = std::move(normals);
  for (glm::vec3& n : vertexNormals_) n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 0.0f, 1.0f);
  const glm::vec3 extent = boundsMax_ - boundsMin_;
  // A point cloud's area is unknown; estimate it from the bounding box's surface, a sphere-like
  // shape covering about half of it.
  area_ = (extent.x * extent.y + extent.y * extent.z + extent.z * extent.x);
  meanSpacing_ = std::sqrt(2.0f * area_ / (std::sqrt(3.0f) * float(std::max<std::size_t>(positions_.size(), 1))));
  if (spacing > 0.0) {
    // The area a hexagonal arrangement of this spacing covers.
    meanSpacing_ = float(spacing);
    area_ = 0.5f * std::sqrt(3.0f) * meanSpacing_ * meanSpacing_ * float(positions_.size());
  }
  meanEdge_ = meanSpacing_;
  cloudGrid_.build(positions_, 2.0f * meanSpacing_);
  control_.positions = positions_;
  control_.normals = vertexNormals_;
  control_.areas.assign(positions_.size(), area_ / float(std::max<std::size_t>(positions_.size(), 1)));
  control_.faces.resize(positions_.size());
  std::iota(control_.faces.begin(), control_.faces.end(), 0u);
}

void TargetSurface::computeBounds() {
  boundsMin_ = glm::vec3(std::numeric_limits<float>::max());
  boundsMax_ = glm::vec3(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : positions_) boundsMin_ = glm::min(boundsMin_, p), boundsMax_ = glm::max(boundsMax_, p);
  diagonal_ = glm::length(boundsMax_ - boundsMin_);
}

TargetPoint TargetSurface::fromHit(const glm::vec3& query, std::uint32_t face, const glm::vec3& bary,
                                   const glm::vec3& point) const {
  TargetPoint result;
  result.face = face;
  result.bary = bary;
  if (exact_) {
    const SurfacePoint s = exact_->closestPoint(query);
    result.point = s.point;
    result.normal = s.normal;
  } else {
    const glm::uvec3 t = triangles_[face];
    const glm::vec3 n = bary.x * vertexNormals_[t.x] + bary.y * vertexNormals_[t.y] + bary.z * vertexNormals_[t.z];
    const float length = glm::length(n);
    result.point = point;
    result.normal = length > 0.0f ? n / length : triangleNormal(positions_[t.x], positions_[t.y], positions_[t.z]);
  }
  result.distance = glm::length(query - result.point);
  return result;
}

TargetPoint TargetSurface::pointCloudQuery(const glm::vec3& query) const {
  const std::int32_t nearest = cloudGrid_.nearest(query, [](std::uint32_t) { return true; });
  TargetPoint result;
  if (nearest < 0) return result;
  const glm::vec3 p = positions_[std::size_t(nearest)], n = vertexNormals_[std::size_t(nearest)];
  // Foot on the sample's tangent plane: a first-order surface through the nearest sample.
  result.point = query - n * glm::dot(query - p, n);
  result.normal = n;
  result.face = std::uint32_t(nearest);
  result.distance = glm::length(query - result.point);
  return result;
}

TargetPoint TargetSurface::closest(const glm::vec3& query) const {
  if (isPointCloud()) return pointCloudQuery(query);
  const SurfaceHit hit = scene_->closestPoint(query);
  return fromHit(query, hit.face, hit.bary, hit.point);
}

float TargetSurface::distanceToFaces(const glm::vec3& query, std::span<const std::uint32_t> faces, float enough) const {
  float nearest = std::numeric_limits<float>::infinity();
  for (std::uint32_t f : faces) {
    const glm::uvec3 t = triangles_[f];
    nearest = std::min(nearest, closestPointOnTriangle(query, positions_[t.x], positions_[t.y], positions_[t.z]).distanceSquared);
    if (std::sqrt(nearest) < enough) break;
  }
  return std::sqrt(nearest);
}

TargetPoint TargetSurface::closestNear(const glm::vec3& query, std::span<const std::uint32_t> nearFaces) const {
  if (isPointCloud() || nearFaces.empty()) return closest(query);
  // A miss (rounding) falls back to the whole target.
  const SurfaceHit hit = scene_->closestPoint(query, TriangleScene::radiusReaching(distanceToFaces(query, nearFaces)));
  if (!hit.valid) return closest(query);
  return fromHit(query, hit.face, hit.bary, hit.point);
}

TargetPoint TargetSurface::project(const glm::vec3& query, std::uint32_t hint) const {
  if (isPointCloud()) return pointCloudQuery(query);
  if (!walker_) return closest(query);
  const SurfaceHit hit = walker_->project(query, std::min<std::uint32_t>(hint, std::uint32_t(triangles_.size() - 1)));
  if (!hit.valid) return closest(query);  // moved far: a global query is cheaper than a long walk
  return fromHit(query, hit.face, hit.bary, hit.point);
}

}  // namespace sdm
