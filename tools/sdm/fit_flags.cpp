#include "fit_flags.h"

#include <algorithm>
#include <thread>

#include "option_ranges.h"
#include "core/errors.h"

namespace sdm::cli {
namespace {

FitMethod parseMethod(const std::string& text) {
  if (text == "sdm") return FitMethod::Sdm;
  if (text == "paper") return FitMethod::Paper;
  if (text == "som") return FitMethod::Som;
  throw InputError("--method: unknown method '" + text + "' (sdm, paper or som)");
}

DensityMode parseDensity(const std::string& text) {
  if (text == "auto") return DensityMode::Auto;
  if (text == "uniform") return DensityMode::Uniform;
  if (text == "feature") return DensityMode::Feature;
  if (text == "curvature") return DensityMode::Curvature;
  throw InputError("--density: unknown mode '" + text + "' (auto, uniform, feature or curvature)");
}

PlacementMode parsePlacement(const std::string& text) {
  if (text == "auto") return PlacementMode::Auto;
  if (text == "none") return PlacementMode::None;
  throw InputError("--placement: unknown mode '" + text + "' (auto or none)");
}

}  // namespace

void addFitFlags(CLI::App* command, FitFlags& flags, const std::string& progressHelp) {
  FitOptions& f = flags.options;
  command->add_option("--seed", f.seed, "Random seed (same seed, same result on the same backend)")->check(within(ranges::kSeed));
  command->add_option("--method", flags.method, "sdm (default, fold-free), paper (as published) or som (plain Kohonen)");
  command->add_option("--batch", f.batch, "Selections per batch (1 = the paper's sequential order; default 0: automatic)")
      ->check(within(ranges::kBatch));
  command->add_option("--threads", f.threads, "Worker threads (default 0: all cores)")->check(within(ranges::kThreads));
  command->add_option("--backend", flags.backend, "auto (a Vulkan GPU when there is one, else the CPU), cpu or vulkan");
  command->add_option("--device", flags.device, "Vulkan device by index or part of its name (see `sdm devices`)");
  command->add_option("--density", flags.density,
                      "Vertex density: auto (feature for --method sdm, else uniform), uniform, feature (more vertices where "
                      "the target is thinner than the faces; sdm only) or curvature (eq. 19)");
  command->add_option("--beta", f.beta, "Curvature density floor beta (eq. 19)")->capture_default_str()->check(within(ranges::kBeta));
  command->add_option("--target-points", f.targetPoints, "Resample the target with N control points (default 0: its vertices)")
      ->check(within(ranges::kTargetPoints));
  command->add_option("--placement", flags.placement, "auto (template encloses target / primitive placed in template) or none");
  command->add_option("--primitive-scale", flags.primitiveFraction,
                      "Size of an automatically placed primitive target relative to the template")
      ->capture_default_str()
      ->check(within(ranges::kPrimitiveScale));
  command->add_option("--eta0", f.eta0,
                      "Selections per learning pass, in units of max(control points, vertices) (default " +
                          CLI::detail::to_string(tuning::kSdmEta0) + "; paper and som " + CLI::detail::to_string(tuning::kPaperEta0) + ")")
      ->check(within(ranges::kEta0));
  command->add_option("--eta1", f.eta1, "Learning restarts after foldovers (paper method; default " + std::to_string(tuning::kPaperEta1) + ")")->check(within(ranges::kEta1));
  command->add_option("--finish-sweeps", f.finishSweeps, "Relaxation sweeps of the fold-free finish (default 0: automatic)")
      ->check(within(ranges::kFinishSweeps));
  command->add_option("--finish-pull-sweeps", f.finishPullSweeps, "Sweeps over which the pull toward the learned correspondences fades")
      ->check(within(ranges::kFinishPullSweeps));
  command->add_option("--finish-lambda", f.finishLambda, "Area weight of the finish's distortion energy, and of the template's own sphere map")
      ->capture_default_str()
      ->check(within(ranges::kFinishLambda));
  command->add_option("--finish-sphere-eta", f.finishSphereEta, "Selections per vertex of the finish's learning on the sphere")
      ->check(within(ranges::kFinishSphereEta));
  command->add_option("--finish-coverage-rounds", f.finishCoverageRounds,
                      "Passes of the repair that closes gaps between the fit and the target (0: none)")
      ->capture_default_str()
      ->check(within(ranges::kFinishCoverageRounds));
  command->add_option("--finish-refine-passes", f.finishRefinePasses,
                      "Local refinements around faces still flipped or crossing after the repairs (0: none)")
      ->capture_default_str()
      ->check(within(ranges::kFinishRefinePasses));
  command->add_option("--finish-retries", f.finishRetries,
                      "Attempts of the finish again, from a slightly tilted start, while faces are left flipped or crossing "
                      "(the best is kept; 0: none)")
      ->capture_default_str()
      ->check(within(ranges::kFinishRetries));
  command->add_flag("--finish-sparse-at-crossings", f.finishSparseAtCrossings,
                    "Few template vertices where the target crosses itself, so that larger faces span the crossings "
                    "(an arm pushed into the torso); a thin part that crosses itself, a tail, may fare worse");
  command->add_option("--progress", flags.progress, progressHelp);
  command->add_flag("--verbose", f.verbose, "More log lines");
}

void applyFitFlags(const FitFlags& flags, FitRequest& request) {
  request.options = flags.options;
  request.options.method = parseMethod(flags.method);
  request.options.density = parseDensity(flags.density);
  if (request.options.density == DensityMode::Feature && request.options.method != FitMethod::Sdm)
    throw InputError("--density feature acts in the fold-free finish, which only --method sdm has");
  if (request.options.finishSparseAtCrossings && request.options.method != FitMethod::Sdm)
    throw InputError("--finish-sparse-at-crossings acts in the fold-free finish, which only --method sdm has");
  request.placement = parsePlacement(flags.placement);
  request.primitiveFraction = flags.primitiveFraction;
}

nlohmann::json fitSettingsJson(const FitFlags& flags) {
  const FitOptions& f = flags.options;
  const auto optional = [](const auto& value) { return value ? nlohmann::json(*value) : nlohmann::json(nullptr); };
  return {{"method", flags.method},
          {"density", flags.density},
          {"placement", flags.placement},
          {"primitive_scale", flags.primitiveFraction},
          {"backend", flags.backend},
          {"device", flags.device},
          {"batch", f.batch},
          {"beta", f.beta},
          {"target_points", f.targetPoints},
          {"eps_start", f.epsStart},
          {"eps_end", f.epsEnd},
          {"sigma_start", optional(f.sigmaStart)},
          {"sigma_end", f.sigmaEnd},
          {"alpha", f.alpha},
          {"eta0", optional(f.eta0)},
          {"eta1", optional(f.eta1)},
          {"restart_factor", f.restartFactor},
          {"zeta_edges", f.zetaEdges},
          {"tau_spacings", f.tauSpacings},
          {"w", f.w},
          {"theta_e", f.thetaE},
          {"energy_sweeps", f.energySweeps},
          {"finish_sweeps", f.finishSweeps},
          {"finish_pull_sweeps", f.finishPullSweeps},
          {"finish_lambda", f.finishLambda},
          {"finish_sphere_eta", f.finishSphereEta},
          {"finish_coverage_rounds", f.finishCoverageRounds},
          {"finish_refine_passes", f.finishRefinePasses},
          {"finish_retries", f.finishRetries},
          {"finish_sparse_at_crossings", f.finishSparseAtCrossings}};
}

int fitThreads(const FitFlags& flags) {
  const int threads = flags.options.threads > 0 ? flags.options.threads : int(std::thread::hardware_concurrency());
  return std::max(threads, 1);
}

}  // namespace sdm::cli
