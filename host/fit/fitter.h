#pragma once
// One fit, start to end: the learning (paper section 3.3), the paper's restarts and energy
// minimization, or sdm's fold-free finish, with a JSON report of what was done and how long it took.
#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/progress.h"
#include "fit/finish_report.h"
#include "fit/fit_backend.h"
#include "fit/fit_options.h"
#include "fit/sphere_maps.h"
#include "surface/target_surface.h"

namespace sdm {

/// A feature constraint resolved to welded template vertex and a point on the target.
struct ResolvedFeature {
  std::uint32_t vertex;
  glm::vec3 point;
  glm::vec3 normal;
};

struct FitProblem {
  std::vector<glm::vec3> start;  // template positions, placed around the target (welded)
  std::vector<glm::vec3> rest;   // template positions as modelled: the shapes the finish keeps
  std::vector<glm::uvec3> triangles;
  const TargetSurface* target = nullptr;
  bool targetIsSphere = false;  // a sphere primitive: every turn of a sphere map fits it as well
  std::vector<ResolvedFeature> features;
  /// The template's sphere map for the finish's area weight, computed once for a batch of fits;
  /// null: the finish computes it.
  std::shared_ptr<const TemplateSphereMap> templateMap;
};

struct FitOutcome {
  std::vector<glm::vec3> positions;  // welded
  std::vector<std::uint8_t> anchored;
  nlohmann::json report;             // "parameters", "phases", "learning", "finish", ...
  std::optional<FinishReport> finish;  // the fold-free finish's stages (--method sdm onto a mesh)
};

/// The parameters actually used for this mesh size. Throws InputError, naming --eta0 or
/// --finish-sphere-eta, when the selections a pass would exceed tuning::kMaxSelectionsPerPass.
FitParameters resolveParameters(const FitOptions& options, std::size_t templateVertices, std::size_t controlPoints);

FitOutcome runFit(const FitProblem& problem, const FitOptions& options, FitBackend& backend, ProgressSink& progress);

}  // namespace sdm
