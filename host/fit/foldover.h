#pragma once
// Foldover tests on the fitted mesh.
//  - The paper's test (section 3.2.3), with Embree rays: a vertex is folded when the line along
//    its normal meets, within a short distance, a face that is topologically near it but not one of
//    its own. The learning restarts (eq. 14) when any vertex is folded.
//  - Flipped faces: a face whose normal points against the target's outward normal at the target
//    point closest to the face's centre (what `sdm eval` counts).
#include <span>
#include <vector>

#include "core/tuning.h"
#include "geometry/mesh_topology.h"
#include "surface/target_surface.h"

namespace sdm {

/// Vertices that fail the paper's foldover test. `reach` is the ray length, `rings` how far (in
/// edges) a hit face may be and still count as near.
std::vector<std::uint32_t> foldedVertices(const MeshTopology& topology, std::span<const glm::uvec3> triangles,
                                          std::span<const glm::vec3> positions, float reach,
                                          std::uint32_t rings = tuning::kFoldNearRings);

/// Faces whose normal disagrees with the target normal at the closest target point.
std::vector<std::uint32_t> flippedFaces(std::span<const glm::uvec3> triangles, std::span<const glm::vec3> positions,
                                        const TargetSurface& target);

}  // namespace sdm
