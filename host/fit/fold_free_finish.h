#pragma once
// sdm's fold-free finish for mesh targets (the method notes part C; docs/fitting.md).
//
// The learning leaves a mesh near the target with folds and webs (part B.6). The finish moves the
// fit into a domain where fold-freeness can be kept by construction:
//  1. the target gets a one-to-one map onto the sphere (sphere_embedding.h; radial projection for
//     convex primitives), and so does the template (radial projection when it is star-shaped);
//  2. each template vertex's learned position, taken to its closest target point, gives a sphere
//     point: the correspondence the learning found;
//  3. the template's own sphere map, rotated to best match those points, is a valid start: every
//     face positive, the surface covered once (a template that already lies on the target starts
//     from its own closest points there instead, when no face turns over on the sphere);
//  4. vertices move on the sphere (the barrier energy never lets a face turn over) while the
//     energy is measured on the target, pulled toward the learned correspondences at first and
//     toward feature points throughout (lifted_relaxation.h);
//  5. the result is lifted onto the target;
//  6. repairs on the lifted fit, every move on the sphere within the vertex's star: faces still
//     flipped or crossing (flip_repair.h), parts of the target no face comes near and faces that
//     stand off it (coverage_repair.h, never adding a flip or a crossing), then smaller faces
//     around what is still bad (local_refinement.h, kept only when it leaves fewer bad faces).
// Steps 3-6 are one attempt; while it leaves faces bad it is run again from a tilted turn.
// finish_stages.h has each stage; finish_report.h what they report.
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/progress.h"
#include "core/tuning.h"
#include "fit/finish_report.h"
#include "fit/finish_stages.h"
#include "fit/sphere_maps.h"
#include "geometry/mesh_topology.h"
#include "surface/target_surface.h"

namespace sdm {

struct FinishOptions {
  double sphereEta = 0.0;  // selections of the learning on the sphere, per template vertex (0: none)
  double sphereSigma = tuning::kSphereLearningSigma;  // its starting neighbourhood width (rings)
  std::uint64_t seed = 1;
  std::span<const double> selectionWeights;  // per control point (uniform or eq. 19)
  int sweeps = tuning::kRelaxSweeps;  // relaxation sweeps on the target (0: none, the start kept)
  int pullSweeps = 0;                 // the pull toward the learning's correspondences fades over these
  double lambda = tuning::kRelaxLambda;  // the relaxation's area weight
  int flipRepairRounds = tuning::kFlipRepairRounds;  // 0: no flip repair (and no refinement)
  int refinePasses = tuning::kRefinePasses;
  int coverageRepairRounds = tuning::kCoverageRepairRounds;  // 0: no coverage repair
  std::span<const double> targetDensity;  // wanted vertex density per target vertex, or empty (uniform)
  const TargetSphereMap* targetMap = nullptr;  // computed by the finish when not given
  const TemplateSphereMap* templateMap = nullptr;  // for `lambda`; computed by the finish when not given
  int retries = tuning::kFinishRetries;
  /// targetDensity is sparse where the target crosses itself (the fit's --finish-sparse-at-crossings):
  /// the report's words then do not suggest it.
  bool sparseAtCrossings = false;
  /// Two retries at a time on threads of their own, the second dropped if the first is fold-free:
  /// the same result as one after the other (the repairs use about one core each).
  bool retriesSideBySide = false;
};

struct FinishResult {
  std::vector<glm::vec3> positions;
  FinishReport report;
};

FinishResult foldFreeFinish(std::span<const glm::vec3> rest, std::span<const glm::uvec3> triangles,
                            const MeshTopology& topology, std::span<const glm::vec3> learned, const TargetSurface& target,
                            std::span<const FinishFeature> features, const FinishOptions& options, ProgressSink& progress);

}  // namespace sdm
