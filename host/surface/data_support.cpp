#include "surface/data_support.h"

#include <glm/geometric.hpp>

#include <unordered_map>

namespace sdm {
namespace {

// Barycentric weight below which a closest point lies on the triangle's opposite edge.
constexpr float kOnEdgeWeight = 1e-4f;
// A point within this share of the data's mean edge of an open border still lies on the data.
constexpr float kRimToleranceEdges = 0.1f;

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
}

}  // namespace

DataSupport::DataSupport(const DataReference& reference) : reference_(reference) {
  const TargetSurface& data = reference.data;
  if (data.isPointCloud() || !reference.proxyOnData.empty()) return;
  std::unordered_map<std::uint64_t, std::uint32_t> uses;
  uses.reserve(data.triangles().size() * 3);
  for (const glm::uvec3& t : data.triangles())
    for (int k = 0; k < 3; ++k) ++uses[edgeKey(t[k], t[(k + 1) % 3])];
  for (const auto& [key, count] : uses)
    if (count == 1) {
      borderEdges_.insert(key);
      borderVertices_.insert(std::uint32_t(key >> 32));
      borderVertices_.insert(std::uint32_t(key & 0xffffffffu));
    }
  rimTolerance_ = kRimToleranceEdges * data.meanEdgeLength();
}

float DataSupport::distance(const glm::vec3& p) const {
  const TargetPoint hit = reference_.data.closest(p);
  if (!reference_.data.isPointCloud()) return hit.distance;
  return glm::length(p - reference_.data.positions()[hit.face]);  // to the sample, not to its tangent plane
}

bool DataSupport::onBorder(const TargetPoint& hit) const {
  const glm::uvec3 t = reference_.data.triangles()[hit.face];
  for (int k = 0; k < 3; ++k) {
    if (hit.bary[k] >= kOnEdgeWeight) continue;
    const std::uint32_t a = t[(k + 1) % 3], b = t[(k + 2) % 3];
    if (borderEdges_.count(edgeKey(a, b))) return true;
    // At a corner (two weights near 0) the point is on the border when that vertex is.
    if (hit.bary[(k + 1) % 3] < kOnEdgeWeight && borderVertices_.count(b)) return true;
    if (hit.bary[(k + 2) % 3] < kOnEdgeWeight && borderVertices_.count(a)) return true;
  }
  return false;
}

bool DataSupport::over(const glm::vec3& p) const {
  if (!reference_.proxyOnData.empty()) return reference_.proxyOnData[reference_.proxy.closest(p).face] != 0;
  const TargetPoint hit = reference_.data.closest(p);
  if (reference_.data.isPointCloud()) return glm::length(p - reference_.data.positions()[hit.face]) <= reference_.reach;
  if (hit.distance <= rimTolerance_) return true;
  return hit.distance <= reference_.reach && !onBorder(hit);
}

}  // namespace sdm
