#pragma once
// Template vertices that live on the sphere of a SphericalAtlas and are measured on its surface:
// each vertex moves on the sphere (where the barrier keeps every template face positive, so the
// fit stays one-to-one and fold-free), while the distortion energy of its faces is evaluated on
// the target surface the sphere maps to (so vertices spread evenly over the target, legs and ears
// included). Optional pulls draw vertices toward given sphere points (the SDM's correspondences,
// feature points).
#include <span>
#include <vector>

#include "core/progress.h"
#include "geometry/mesh_topology.h"
#include "param/reference_shapes.h"
#include "core/tuning.h"
#include "param/spherical_atlas.h"

namespace sdm {

struct LiftedMesh {
  std::vector<glm::dvec3> sphere;   // y: unit vectors
  std::vector<AtlasPoint> at;       // where y lies in the atlas
  std::vector<glm::dvec3> surface;  // z = lift(y)
  std::vector<glm::dvec3> normal;   // surface normal at z
};

/// Locates and lifts every vertex (global search, then walks).
void liftAll(const SphericalAtlas& atlas, LiftedMesh& mesh);

struct LiftedRelaxOptions {
  int sweeps = tuning::kRelaxSweeps;
  double lambda = tuning::kRelaxLambda;  // area weight
  double pull = tuning::kLiftedPullStrength;  // initial pull strength (in units of the ring's energy per spacing^2)
  int pullSweeps = 0;                         // the pull fades linearly to 0 over these sweeps
  double epsStart = tuning::kLiftedEpsStart, epsEnd = tuning::kLiftedEpsEnd;  // regularization of the target-side energy
};

struct LiftedRelaxResult {
  int sweeps = 0;
  std::size_t invertedOnSphere = 0;
  double seconds = 0.0;
};

/// `pullTargets` (sphere points, one per vertex, or empty) and `pullBoost` (multipliers, one per
/// vertex, or empty; a boost keeps pulling after the fade, for features).
LiftedRelaxResult relaxLifted(const SphericalAtlas& atlas, const MeshTopology& topology,
                              std::span<const glm::uvec3> triangles, const ReferenceShapes& reference,
                              std::span<const std::uint8_t> fixed, std::span<const glm::dvec3> pullTargets,
                              std::span<const double> pullBoost, LiftedMesh& mesh, const LiftedRelaxOptions& options,
                              ProgressSink& progress);

}  // namespace sdm
