#pragma once
// A uniform grid over the bounding boxes of a mesh's faces, for finding the faces whose box meets a
// query box: the candidates of an exact triangle test. A face is listed in every cell its box
// meets, so a query visits the faces of the few cells its box meets and no hierarchy. Faces whose
// box spans many cells (slivers across a thin part) are kept in one list that every query visits.
// Rebuilding is linear (a counting sort), so a moving mesh is re-gridded whenever it has moved.
#include <glm/vec3.hpp>

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace sdm {

class FaceBoxGrid {
 public:
  /// Cells at most per face (count): the grid's memory stays linear in the faces however they are
  /// spread out (the cells are enlarged until it does).
  static constexpr std::size_t kMaxCellsPerFace = 8;

  /// Grids the faces' boxes. Cells are cubes whose side is `cellExtents` times the mean longest
  /// side of a face's box; a face whose box meets more than `wideCells` cells goes in the list every
  /// query visits. Faces with a corner that is not finite are left out (no query can meet them).
  void build(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles, float cellExtents,
             std::size_t wideCells);

  /// Calls visit(face) for every face whose box meets the box [low, high] (some faces more than
  /// once, and some whose box does not meet it: the caller tests them exactly).
  template <typename Visit>
  void forEachFaceMeeting(const glm::vec3& low, const glm::vec3& high, Visit&& visit) const;

 private:
  glm::ivec3 cellOf(const glm::vec3& p) const;
  std::size_t cellIndex(int x, int y, int z) const { return (std::size_t(z) * std::size_t(dims_.y) + std::size_t(y)) * std::size_t(dims_.x) + std::size_t(x); }

  glm::vec3 origin_{0.0f};
  float cellSize_ = 1.0f;
  glm::ivec3 dims_{0};
  std::vector<std::uint32_t> cellStart_;  // cells + 1 offsets into cellFaces_
  std::vector<std::uint32_t> cellFaces_;
  std::vector<std::uint32_t> wideFaces_;  // faces visited by every query
};

inline glm::ivec3 FaceBoxGrid::cellOf(const glm::vec3& p) const {
  const glm::vec3 c = (p - origin_) / cellSize_;
  // Clamped before the conversion, so that any float (NaN too) gives a cell inside the grid.
  auto axis = [](float t, int cells) { return !(t >= 0.0f) ? 0 : t >= float(cells - 1) ? cells - 1 : int(t); };
  return {axis(c.x, dims_.x), axis(c.y, dims_.y), axis(c.z, dims_.z)};
}

template <typename Visit>
void FaceBoxGrid::forEachFaceMeeting(const glm::vec3& low, const glm::vec3& high, Visit&& visit) const {
  for (std::uint32_t f : wideFaces_) visit(f);
  if (dims_.x == 0) return;
  const glm::ivec3 lo = cellOf(low), hi = cellOf(high);
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) {
        const std::size_t cell = cellIndex(x, y, z);
        for (std::uint32_t i = cellStart_[cell]; i < cellStart_[cell + 1]; ++i) visit(cellFaces_[i]);
      }
}

}  // namespace sdm
