#pragma once
// The SDM's competitive learning carried out on the sphere, without ever folding.
//
// The target's control points are taken to the sphere through the target's sphere map (so a leg
// that the map squeezes into a small region keeps its share of points), and a valid spherical
// configuration of the template learns them: each drawn point pulls its winner (the nearest
// vertex) and the winner's ring neighbourhood toward it (eqs. 9-11, 17), but a vertex only moves
// as far as keeps all its faces positively oriented. The learning spreads the template over the
// target as the control points are spread (area-uniform, or by curvature with eq. 19), and a
// feature point always wins its vertex (eq. 20).
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/progress.h"
#include "core/tuning.h"
#include "geometry/mesh_topology.h"

namespace sdm {

struct SphereLearningOptions {
  std::size_t selections = 0;
  double epsStart = tuning::kSphereLearningEpsStart, epsEnd = tuning::kSphereLearningEpsEnd;
  double sigmaStart = tuning::kSphereLearningSigma, sigmaEnd = tuning::kSphereLearningSigmaEnd;  // rings
  std::uint64_t seed = 1;
};

struct SphereFeature {
  std::uint32_t vertex;
  glm::dvec3 point;  // on the sphere
};

struct SphereLearningResult {
  std::size_t selections = 0, moves = 0, shortened = 0, refused = 0;
  double seconds = 0.0;
};

/// Learns `points` (unit vectors, drawn by `weights`) into `sphere`, which must be valid.
SphereLearningResult learnOnSphere(const MeshTopology& topology, std::span<const glm::uvec3> triangles,
                                   std::vector<glm::dvec3>& sphere, std::span<const glm::dvec3> points,
                                   std::span<const double> weights, std::span<const SphereFeature> features,
                                   const SphereLearningOptions& options, ProgressSink& progress);

}  // namespace sdm
