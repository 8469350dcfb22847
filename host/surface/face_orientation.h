#pragma once
// Which faces of a fitted mesh face the wrong way: a face is flipped when its normal points into
// the target rather than out of it, judged at the target point closest to the face's centroid.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/triangle_geometry.h"
#include "surface/data_support.h"
#include "surface/target_surface.h"

namespace sdm {

struct FaceOrientation {
  std::vector<std::uint32_t> flipped;  // ascending face indices
  std::vector<std::uint32_t> degenerate;  // ascending: faces without a usable normal, never counted as flipped
};

/// Each face judged by faceOnTarget (surface/face_on_target.h), the rule the finish repairs by; a face that
/// repeats a vertex is degenerate. Parallel over faces.
FaceOrientation classifyFaceOrientation(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                        const TargetSurface& target);

/// The faces a fit's report calls flipped. Without `support`, as above. With a prepared target's
/// data (`target` is then its proxy; `support` tells where the data lies, built once per data): a face over data is judged against the data's normal, one
/// elsewhere against the proxy's; a proxy that holds the data, and a point cloud's proxy, judge
/// every face (docs/metrics.md).
FaceOrientation classifyFaceOrientation(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                        const TargetSurface& target, const DataSupport* support);

}  // namespace sdm
