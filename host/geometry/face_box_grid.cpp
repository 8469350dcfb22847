#include "geometry/face_box_grid.h"

#include <glm/common.hpp>

#include <cmath>
#include <limits>

namespace sdm {

void FaceBoxGrid::build(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles, float cellExtents,
                        std::size_t wideCells) {
  cellStart_.clear();
  cellFaces_.clear();
  wideFaces_.clear();
  dims_ = glm::ivec3(0);
  std::vector<glm::vec3> low(triangles.size()), high(triangles.size());
  std::vector<std::uint8_t> finite(triangles.size(), 0);
  glm::vec3 all0(std::numeric_limits<float>::infinity()), all1(-std::numeric_limits<float>::infinity());
  double extentSum = 0.0;
  std::size_t counted = 0;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const glm::vec3 a = positions[triangles[f].x], b = positions[triangles[f].y], c = positions[triangles[f].z];
    low[f] = glm::min(a, glm::min(b, c));
    high[f] = glm::max(a, glm::max(b, c));
    // min and max pass a NaN by: the corners themselves are asked.
    const glm::vec3 sum = a + b + c, side = high[f] - low[f];
    if (!(std::isfinite(sum.x) && std::isfinite(sum.y) && std::isfinite(sum.z) && std::isfinite(side.x) &&
          std::isfinite(side.y) && std::isfinite(side.z)))
      continue;
    finite[f] = 1;
    all0 = glm::min(all0, low[f]);
    all1 = glm::max(all1, high[f]);
    extentSum += std::max({side.x, side.y, side.z});
    ++counted;
  }
  if (counted == 0) return;
  const glm::vec3 span = all1 - all0;
  const double longest = std::max({span.x, span.y, span.z});
  double cell = std::max(cellExtents * extentSum / double(counted), 1e-6 * longest);
  if (!(cell > 0.0)) cell = 1.0;  // every face is one point
  auto cellsAlong = [&](float length) { return std::floor(double(length) / cell) + 1.0; };
  while (cellsAlong(span.x) * cellsAlong(span.y) * cellsAlong(span.z) > double(kMaxCellsPerFace * counted)) cell *= 1.25;
  origin_ = all0;
  cellSize_ = float(cell);
  dims_ = glm::ivec3(int(cellsAlong(span.x)), int(cellsAlong(span.y)), int(cellsAlong(span.z)));
  const std::size_t cells = std::size_t(dims_.x) * std::size_t(dims_.y) * std::size_t(dims_.z);
  // Counting sort of (cell, face) entries: counts, offsets, then the faces in order.
  cellStart_.assign(cells + 1, 0);
  auto forCells = [&](std::size_t f, auto&& use) {
    const glm::ivec3 lo = cellOf(low[f]), hi = cellOf(high[f]);
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) use(cellIndex(x, y, z));
  };
  std::vector<std::uint8_t> wide(triangles.size(), 0);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    if (!finite[f]) continue;
    const glm::ivec3 size = cellOf(high[f]) - cellOf(low[f]) + 1;
    if (std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z) > wideCells) {
      wide[f] = 1;
      wideFaces_.push_back(std::uint32_t(f));
      continue;
    }
    forCells(f, [&](std::size_t c) { ++cellStart_[c + 1]; });
  }
  for (std::size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  cellFaces_.resize(cellStart_[cells]);
  std::vector<std::uint32_t> next(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t f = 0; f < triangles.size(); ++f)
    if (finite[f] && !wide[f]) forCells(f, [&](std::size_t c) { cellFaces_[next[c]++] = std::uint32_t(f); });
}

}  // namespace sdm
