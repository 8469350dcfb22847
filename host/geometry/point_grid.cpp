#include "geometry/point_grid.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sdm {
namespace {

// floor(extent / size) + 1 cells per axis, the quotient clamped as grid_layout.comp clamps it so
// that the float-to-int conversion stays defined for any size.
glm::ivec3 dimensionsFor(const glm::vec3& extent, float size) {
  const glm::vec3 cells = glm::floor(extent / size);
  return glm::ivec3(glm::min(cells, glm::vec3(PointGrid::kMaxCellsPerAxis))) + 1;
}

std::size_t cellCount(const glm::ivec3& dims) { return std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z); }

}  // namespace

void PointGrid::build(std::span<const glm::vec3> points, float cellSize, std::size_t maxCells) {
  if (std::isnan(cellSize)) throw std::invalid_argument("PointGrid::build: the cell size is NaN");
  points_ = points;
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::vec3& p = points[i];
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
      throw std::invalid_argument("PointGrid::build: point " + std::to_string(i) + " is not finite");
    lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  if (points.empty()) lo = hi = glm::vec3(0.0f);
  const glm::vec3 extent = hi - lo;
  if (!(std::isfinite(extent.x) && std::isfinite(extent.y) && std::isfinite(extent.z)))
    throw std::invalid_argument("PointGrid::build: the points span more than a float can hold");
  // At least 1e-12 of the extent (and never zero or denormal); +infinity (a caller's rule
  // overflowing on a huge box) becomes the largest float, which makes one cell.
  const float smallest = std::max(1e-12f * std::max({extent.x, extent.y, extent.z, 1e-30f}), std::numeric_limits<float>::min());
  cellSize_ = std::min(std::max(cellSize, smallest), std::numeric_limits<float>::max());
  dims_ = dimensionsFor(extent, cellSize_);
  for (int step = 0; step < kMaxGrowthSteps && cellCount(dims_) > std::max<std::size_t>(maxCells, 1); ++step) {
    cellSize_ *= 1.25f;
    dims_ = dimensionsFor(extent, cellSize_);
  }
  origin_ = lo;
  const std::size_t cells = cellCount(dims_);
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
