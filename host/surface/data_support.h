#pragma once
// Where a prepared target's real data lies under a mesh. A fit onto an open scan also covers what
// the scan does not show (a closed hole, the back of a one-sided scan): there it follows the
// proxy, and its distances and orientation are not measured against data that is not there.
#include <cstdint>
#include <span>
#include <unordered_set>

#include <glm/vec3.hpp>

#include "surface/target_surface.h"

namespace sdm {

/// A prepared target's data and how to tell where it lies under a mesh (target_preparation.h).
struct DataReference {
  const TargetSurface& data;
  const TargetSurface& proxy;
  std::span<const std::uint8_t> proxyOnData;  // per proxy triangle: 1 on data, 0 on a patch; empty: judge by distance
  float reach = 0.0f;  // without labels, a point farther than this from the data has none under it
};

class DataSupport {
 public:
  explicit DataSupport(const DataReference& reference);

  /// Distance to the nearest real data: the closest point of the data's triangles, or the nearest
  /// sample of a point cloud.
  float distance(const glm::vec3& p) const;

  /// True when data lies under `p`: its closest proxy triangle is a data triangle (a proxy that
  /// holds the data), or the data is within reach and, for a mesh, its closest point is not on an
  /// open border beyond which `p` lies.
  bool over(const glm::vec3& p) const;

  const DataReference& reference() const { return reference_; }

 private:
  bool onBorder(const TargetPoint& hit) const;

  DataReference reference_;
  std::unordered_set<std::uint64_t> borderEdges_;      // (min << 32 | max) of edges with one triangle
  std::unordered_set<std::uint32_t> borderVertices_;
  float rimTolerance_ = 0.0f;   // a point this close to a border is on the data
};

}  // namespace sdm
