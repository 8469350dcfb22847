#include "geometry/point_grid.h"

#include <algorithm>

namespace sdm {

void PointGrid::build(std::span<const glm::vec3> points, float cellSize, std::size_t maxCells) {
  points_ = points;
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  if (points.empty()) lo = hi = glm::vec3(0.0f);
  const glm::vec3 extent = hi - lo;
  cellSize_ = std::max(cellSize, 1e-12f * std::max({extent.x, extent.y, extent.z, 1e-30f}));
  auto dimsFor = [&](float size) { return glm::ivec3(glm::floor(extent / size)) + 1; };
  dims_ = dimsFor(cellSize_);
  while (std::size_t(dims_.x) * dims_.y * dims_.z > maxCells) {
    cellSize_ *= 1.25f;
    dims_ = dimsFor(cellSize_);
  }
  origin_ = lo;
  const std::size_t cells = std::size_t(dims_.x) * dims_.y * dims_.z;
  cellStart_.assign(cells + 1, 0);
  std::vector<std::uint32_t> cellOfPoint(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::ivec3 c = glm::clamp(cellOf(points[i]), glm::ivec3(0), dims_ - 1);
    cellOfPoint[i] = static_cast<std::uint32_t>(cellIndex(c.x, c.y, c.z));
    ++cellStart_[cellOfPoint[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  cellPoints_.resize(points.size());
  std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) cellPoints_[fill[cellOfPoint[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace sdm
