#pragma once
// A uniform grid over a point set for nearest-point queries with an acceptance test, e.g. the SDM
// winner: the Euclidean-closest vertex on the outer side of a control point. Rebuilding is linear
// and cheap (a counting sort), so moving point sets are re-gridded once per batch.
//
// Ties are broken by the smaller point index, so results do not depend on visiting order: the
// Vulkan winner-search kernel uses the same grid and the same rule.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace sdm {

class PointGrid {
 public:
  /// Cells along one axis at most, before the +1 of the last partial cell: the largest float that
  /// counts whole cells exactly (grid_layout.comp clamps at the same value).
  static constexpr float kMaxCellsPerAxis = 16777216.0f;
  /// Times the cell size is enlarged by 1.25 to fit maxCells at most: from the smallest cell size
  /// (1e-12 of the extent) about 130 steps reach one cell, so this bound is never the one that
  /// stops a finite grid; it keeps the loop finite whatever the input (grid_layout.comp has it too).
  static constexpr int kMaxGrowthSteps = 512;
  /// Cells from the grid beyond which a query's cell coordinates are clamped: ints hold them, and
  /// shells are searched only from where they meet the grid.
  static constexpr float kFarCells = 16777216.0f;

  /// Grids `points` with cubic cells of side `cellSize`, enlarged if the grid would exceed maxCells.
  /// A cell size of +infinity means one cell. Throws std::invalid_argument when a point is not
  /// finite, when the points' bounding box overflows float, or when cellSize is NaN: a grid over
  /// them has no meaning, and the caller has a bug or an input that was not checked.
  void build(std::span<const glm::vec3> points, float cellSize, std::size_t maxCells = std::size_t(1) << 22);

  /// Nearest point (squared distance, ties to the smaller index) among those with accept(index),
  /// within maxDistance. Returns -1 when there is none, and for a query that is not finite.
  template <typename Accept>
  std::int32_t nearest(const glm::vec3& query, Accept&& accept,
                       float maxDistance = std::numeric_limits<float>::infinity()) const;

  /// Calls visit(index, squaredDistance) for every point within `radius` of query (none when the
  /// query or the radius is NaN).
  template <typename Visit>
  void forEachWithin(const glm::vec3& query, float radius, Visit&& visit) const;

  // The layout, exposed for uploading the same grid to the GPU.
  glm::vec3 origin() const { return origin_; }
  float cellSize() const { return cellSize_; }
  glm::ivec3 dimensions() const { return dims_; }
  std::span<const std::uint32_t> cellStart() const { return cellStart_; }    // cells + 1 offsets
  std::span<const std::uint32_t> cellPoints() const { return cellPoints_; }  // point indices by cell
  std::span<const glm::vec3> points() const { return points_; }

  static float squaredDistance(const glm::vec3& a, const glm::vec3& b) {
    const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
    return dx * dx + dy * dy + dz * dz;
  }

 private:
  glm::ivec3 cellOf(const glm::vec3& p) const;
  std::size_t cellIndex(int x, int y, int z) const { return (std::size_t(z) * dims_.y + y) * dims_.x + x; }
  template <typename Visit>
  void visitShell(const glm::ivec3& centre, int r, Visit&& visitCell) const;

  std::span<const glm::vec3> points_;
  glm::vec3 origin_{0.0f};
  float cellSize_ = 1.0f;
  glm::ivec3 dims_{1};
  std::vector<std::uint32_t> cellStart_;
  std::vector<std::uint32_t> cellPoints_;
};

// ---- implementation of the templates ----

// The cell holding p, outside the grid too (a query outside the points' box has its shells
// counted from where it is, so that the distance bound of nearest() stays tight), its coordinates
// clamped to +-kFarCells so that the float-to-int conversion stays defined for any p. NaN counts
// as below the grid.
inline glm::ivec3 PointGrid::cellOf(const glm::vec3& p) const {
  const glm::vec3 c = (p - origin_) / cellSize_;
  auto axis = [](float t) { return !(t >= -kFarCells) ? -int(kFarCells) : t >= kFarCells ? int(kFarCells) : int(std::floor(t)); };
  return {axis(c.x), axis(c.y), axis(c.z)};
}

template <typename Visit>
void PointGrid::visitShell(const glm::ivec3& centre, int r, Visit&& visitCell) const {
  const int z0 = std::max(centre.z - r, 0), z1 = std::min(centre.z + r, dims_.z - 1);
  const int y0 = std::max(centre.y - r, 0), y1 = std::min(centre.y + r, dims_.y - 1);
  for (int z = z0; z <= z1; ++z) {
    for (int y = y0; y <= y1; ++y) {
      const bool onFace = std::abs(z - centre.z) == r || std::abs(y - centre.y) == r;
      if (onFace) {
        const int x0 = std::max(centre.x - r, 0), x1 = std::min(centre.x + r, dims_.x - 1);
        for (int x = x0; x <= x1; ++x) visitCell(cellIndex(x, y, z));
      } else {
        if (centre.x - r >= 0 && centre.x - r < dims_.x) visitCell(cellIndex(centre.x - r, y, z));
        if (r > 0 && centre.x + r >= 0 && centre.x + r < dims_.x) visitCell(cellIndex(centre.x + r, y, z));
      }
    }
  }
}

template <typename Accept>
std::int32_t PointGrid::nearest(const glm::vec3& query, Accept&& accept, float maxDistance) const {
  if (points_.empty() || !(std::isfinite(query.x) && std::isfinite(query.y) && std::isfinite(query.z))) return -1;
  const glm::ivec3 centre = cellOf(query);
  // Distance from the query to the walls of its own cell: every cell of shell r >= 1 is at least
  // (r - 1) * cellSize + wall away.
  const glm::vec3 local = (query - origin_) / cellSize_ - glm::vec3(centre);
  const float wall = cellSize_ * std::max(0.0f, std::min({local.x, local.y, local.z, 1.0f - local.x, 1.0f - local.y, 1.0f - local.z}));
  const int lastShell = std::max({std::abs(centre.x), std::abs(centre.y), std::abs(centre.z), std::abs(dims_.x - 1 - centre.x),
                                  std::abs(dims_.y - 1 - centre.y), std::abs(dims_.z - 1 - centre.z)});
  float best = maxDistance < std::numeric_limits<float>::infinity() ? maxDistance * maxDistance
                                                                     : std::numeric_limits<float>::infinity();
  std::int32_t bestIndex = -1;
  // Shells nearer than this to a centre outside the grid hold no cell of it.
  const int firstShell = std::max({0, -centre.x, centre.x - dims_.x + 1, -centre.y, centre.y - dims_.y + 1, -centre.z,
                                   centre.z - dims_.z + 1});
  for (int r = firstShell; r <= lastShell; ++r) {
    if (r > 0) {
      const float bound = float(r - 1) * cellSize_ + wall;
      if (bound * bound > best) break;
    }
    visitShell(centre, r, [&](std::size_t cell) {
      for (std::uint32_t i = cellStart_[cell]; i < cellStart_[cell + 1]; ++i) {
        const std::uint32_t index = cellPoints_[i];
        const float d = squaredDistance(points_[index], query);
        if (d > best || (d == best && std::int32_t(index) > bestIndex && bestIndex >= 0)) continue;
        if (!accept(index)) continue;
        best = d;
        bestIndex = std::int32_t(index);
      }
    });
  }
  return bestIndex;
}

template <typename Visit>
void PointGrid::forEachWithin(const glm::vec3& query, float radius, Visit&& visit) const {
  if (points_.empty() || std::isnan(query.x + query.y + query.z + radius)) return;
  const glm::ivec3 lo = glm::max(cellOf(query - glm::vec3(radius)), glm::ivec3(0));
  const glm::ivec3 hi = glm::min(cellOf(query + glm::vec3(radius)), dims_ - 1);
  const float r2 = radius * radius;
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) {
        const std::size_t cell = cellIndex(x, y, z);
        for (std::uint32_t i = cellStart_[cell]; i < cellStart_[cell + 1]; ++i) {
          const std::uint32_t index = cellPoints_[i];
          const float d = squaredDistance(points_[index], query);
          if (d <= r2) visit(index, d);
        }
      }
}

}  // namespace sdm
