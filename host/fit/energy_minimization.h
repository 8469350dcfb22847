#pragma once
// The paper's error (eq. 3) and energy minimization (section 3.3 step 9, eqs. 15 and 18): every
// control point corresponds to the nearest face whose plane's perpendicular foot lies inside it;
// each vertex then tries the candidates v + w (p - v) for the points of its faces and keeps the
// one with the least energy E(v) = sum of squared point-to-plane distances over its faces.
#include <span>
#include <vector>

#include "fit/fit_backend.h"
#include "geometry/mesh_topology.h"
#include "surface/target_surface.h"

namespace sdm {

/// How far the energy minimization's correspondence search reaches (tuning::kEnergyReachSpacings
/// control spacings plus kEnergyReachShare of the diagonal); error D uses it too, so that its
/// figure matches the fit log.
float energyReach(const TargetSurface& target);

/// Omega_m for every face of the mesh at `positions` (points with no face within maxDistance
/// are left out).
FaceCorrespondences correspondFaces(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                    std::span<const glm::vec3> points, float maxDistance);

/// Eq. 3 from per-face sums of squared distances.
double errorD(const MeshTopology& topology, const FaceCorrespondences& correspondences, std::span<const float> faceSums);

struct EnergySweep {
  std::size_t moved = 0;
  double dBefore = 0.0, dAfter = 0.0;
};

/// One sweep over all vertices, colour class by colour class (a vertex's energy depends on its
/// neighbours, which never share its class). With `onTarget`, candidates are projected onto the
/// target first, so vertices stay on it (sdm's finish); the paper lets them leave it.
EnergySweep energySweep(const MeshTopology& topology, std::span<const glm::uvec3> triangles, const TargetSurface& target,
                        FitBackend& backend, const std::vector<std::vector<std::uint32_t>>& colours, float w,
                        bool onTarget, std::span<const std::uint8_t> fixed, std::vector<glm::vec3>& positions,
                        std::vector<std::uint32_t>& hints);

}  // namespace sdm
