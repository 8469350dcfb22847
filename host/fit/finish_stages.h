#pragma once
// The stages of the fold-free finish (fold_free_finish.h lists them in order), each a function
// with a typed result. fold_free_finish.cpp runs them in sequence, and again from a tilted start
// while faces are left bad; finish_report.h writes their results into the fit report.
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/progress.h"
#include "fit/coverage_repair.h"
#include "fit/flip_repair.h"
#include "geometry/mesh_topology.h"
#include "param/lifted_relaxation.h"
#include "param/reference_shapes.h"
#include "param/sphere_learning.h"
#include "param/spherical_atlas.h"
#include "surface/target_surface.h"

namespace sdm {

struct FinishFeature {
  std::uint32_t vertex;
  glm::vec3 point;
};

struct FinishOptions;

/// What every stage reads: the template, the target, its atlas over the target's sphere map, the
/// features and the options.
struct FinishProblem {
  std::span<const glm::vec3> rest;
  std::span<const glm::uvec3> triangles;
  const MeshTopology& topology;
  const TargetSurface& target;
  const SphericalAtlas& atlas;
  std::span<const FinishFeature> features;
  const FinishOptions& options;
};

/// Where the learning left each vertex, taken to its closest target point and onto the target's
/// sphere (a feature vertex: its feature point), and how hard each is pulled there.
struct Correspondences {
  std::vector<glm::dvec3> onSphere;
  std::vector<double> pullBoost;  // 1, or tuning::kFeaturePullBoost for feature vertices
};
Correspondences learnedCorrespondences(const FinishProblem& problem, std::span<const glm::vec3> learned);

/// Reference triangles sized by the wanted vertex density where each face now lies on the target
/// (uniform: all alike; else smaller where the density asks for more vertices).
ReferenceShapes referenceAt(const FinishProblem& problem, const LiftedMesh& mesh);

/// The learning on the sphere's inputs (off unless FinishOptions::sphereEta > 0), the same for
/// every attempt.
struct SphereLearningInputs {
  SphereLearningOptions options;
  std::vector<glm::dvec3> points;  // the control points on the target's sphere
  std::vector<SphereFeature> features;
};
SphereLearningInputs sphereLearningInputs(const FinishProblem& problem, const Correspondences& correspondences);

/// Start: the template's sphere map turned by `turn` (every face positive, the sphere covered
/// once), the learning on the sphere when asked, then located in the atlas and lifted.
struct StartStage {
  SphereLearningResult learning;
  std::size_t invertedOnSphere = 0;
};
StartStage startOnSphere(const FinishProblem& problem, std::span<const glm::dvec3> templateMap, const glm::dmat3& turn,
                         const SphereLearningInputs& learning, LiftedMesh& mesh, ProgressSink& progress);

/// Relaxation: the vertices move on the sphere (no face turns over) while the energy is measured
/// on the target, pulled toward the correspondences at first and the features throughout.
/// `reference` is left at the sizes of the last round.
struct RelaxStage {
  LiftedRelaxResult relaxed;
  std::optional<std::pair<double, double>> referenceAreaRange;  // with a non-uniform density
};
RelaxStage relaxOnTarget(const FinishProblem& problem, const Correspondences& correspondences, LiftedMesh& mesh,
                         ReferenceShapes& reference, ProgressSink& progress);

/// Features: each feature vertex goes exactly onto its point as soon as that keeps its faces
/// positive; the others relax around it, the pull growing, until all are there. Then the whole
/// mesh is lifted.
struct FeatureStage {
  int rounds = 0;
  std::vector<std::uint8_t> pinned;  // per vertex: a feature placed exactly
};
FeatureStage placeFeatures(const FinishProblem& problem, const Correspondences& correspondences,
                           const ReferenceShapes& reference, LiftedMesh& mesh, ProgressSink& progress);

/// Repairs on the lifted fit, every move within the vertex's star: faces flipped or crossing
/// (flip_repair.h), parts of the target no face comes near (coverage_repair.h), smaller faces
/// around what is still bad (local_refinement.h, a pass kept only when it leaves fewer bad
/// faces), faces with points far off the target (the coverage repair's far-point pass), and last,
/// moves anywhere on the target near the ring for faces the sphere could not mend.
struct RefinementStage {
  int passes = 0, kept = 0;
  double seconds = 0.0;  // including the flip repairs it runs
};
struct SurfaceRepairStage {
  std::size_t flippedBefore = 0, intersectingBefore = 0, flippedAfter = 0, intersectingAfter = 0, moves = 0;
  double seconds = 0.0;
};
struct RepairStage {
  std::optional<FlipRepairResult> flips;         // every flip-repair pass summed; none when off
  std::optional<CoverageRepairResult> coverage;  // every coverage pass summed; none when off
  std::optional<CoverageRepairResult> farPoints; // the far-point pass; none with the coverage repair off
  std::optional<RefinementStage> refinement;     // with the flip repair on
  std::optional<SurfaceRepairStage> surface;     // when faces were left for it
  /// Faces flipped, degenerate or crossing as the flip repair last counted them (0 when off).
  std::size_t badFaces() const { return flips ? flips->flippedAfter + flips->intersectingAfter : 0; }
};
RepairStage repairLifted(const FinishProblem& problem, std::span<const std::uint8_t> pinned, LiftedMesh& mesh,
                         ProgressSink& progress);

}  // namespace sdm
