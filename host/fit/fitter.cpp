#include "fit/fitter.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/errors.h"
#include "core/stopwatch.h"
#include "core/tuning.h"
#include "fit/competitive_learning.h"
#include "fit/curvature.h"
#include "fit/energy_minimization.h"
#include "fit/feature_size.h"
#include "fit/fold_free_finish.h"
#include "fit/foldover.h"
#include "fit/surface_untangler.h"
#include "fit/target_map_beside.h"
#include "geometry/mesh_topology.h"

namespace sdm {
namespace {


const char* methodName(FitMethod m) {
  switch (m) {
    case FitMethod::Sdm: return "sdm";
    case FitMethod::Paper: return "paper";
    case FitMethod::Som: return "som";
  }
  return "?";
}

// Selection weights over control points, then feature points (eq. 19 for curvature density).
std::vector<double> selectionWeights(const TargetSurface& target, const FitOptions& options, std::size_t featureCount,
                                     std::vector<float>* curvatureOut) {
  const ControlPoints& control = target.controlPoints();
  std::vector<double> weights(control.size() + featureCount);
  double meanArea = 0.0;
  for (std::size_t i = 0; i < control.size(); ++i) meanArea += control.areas[i];
  meanArea /= double(std::max<std::size_t>(control.size(), 1));
  if (options.density == DensityMode::Curvature && !target.isPointCloud()) {
    const MeshTopology topology(target.positions().size(), target.triangles());
    const std::vector<float> vertexCurvature = absoluteMeanCurvature(target.positions(), target.triangles(), topology);
    std::vector<float> curvature(control.size());
    for (std::size_t i = 0; i < control.size(); ++i) {
      const glm::uvec3 t = target.triangles()[control.faces[i]];
      // Control points are vertices or samples on a face: take the face's mean curvature.
      curvature[i] = (vertexCurvature[t.x] + vertexCurvature[t.y] + vertexCurvature[t.z]) / 3.0f;
    }
    double z = 0.0, area = 0.0;
    for (std::size_t i = 0; i < control.size(); ++i) z += double(curvature[i]) * control.areas[i], area += control.areas[i];
    z = area > 0.0 && z > 0.0 ? z / area : 1.0;
    for (std::size_t i = 0; i < control.size(); ++i) weights[i] = control.areas[i] * (curvature[i] / z + options.beta);
    if (curvatureOut) *curvatureOut = curvature;
  } else {
    for (std::size_t i = 0; i < control.size(); ++i) weights[i] = control.areas[i];
  }
  // A feature point is drawn like tuning::kFeatureDrawWeight ordinary points.
  double mean = 0.0;
  for (std::size_t i = 0; i < control.size(); ++i) mean += weights[i];
  mean /= double(std::max<std::size_t>(control.size(), 1));
  for (std::size_t k = 0; k < featureCount; ++k) weights[control.size() + k] = tuning::kFeatureDrawWeight * mean;
  return weights;
}

// Eq. 19's density per target vertex: C / Z + beta, with Z the area-weighted mean curvature.
std::vector<double> curvatureDensity(const TargetSurface& target, double beta) {
  const MeshTopology topology(target.positions().size(), target.triangles());
  const std::vector<float> c = absoluteMeanCurvature(target.positions(), target.triangles(), topology);
  std::vector<double> area(c.size(), 0.0);
  for (const glm::uvec3& t : target.triangles()) {
    const double a = 0.5 * glm::length(glm::cross(glm::dvec3(target.positions()[t.y] - target.positions()[t.x]),
                                                  glm::dvec3(target.positions()[t.z] - target.positions()[t.x])));
    for (int k = 0; k < 3; ++k) area[t[k]] += a / 3.0;
  }
  double z = 0.0, total = 0.0;
  for (std::size_t v = 0; v < c.size(); ++v) z += double(c[v]) * area[v], total += area[v];
  z = z > 0.0 ? z / total : 1.0;
  std::vector<double> density(c.size());
  for (std::size_t v = 0; v < c.size(); ++v) density[v] = double(c[v]) / z + beta;
  return density;
}

nlohmann::json passJson(const PassStatistics& s) {
  return {{"selections", s.selections}, {"batches", s.batches}, {"without_winner", s.withoutWinner},
          {"vertex_moves", s.vertexMoves}, {"anchored_at_end", s.anchored}, {"seconds", s.seconds}};
}

// ceil(perUnit * units) selections, refused (naming `option`) when not a finite count within
// tuning::kMaxSelectionsPerPass: a negative or NaN eta0 would otherwise wrap to about 2^64.
std::size_t boundedSelections(double perUnit, std::size_t units, const char* unitName, const char* option) {
  const double selections = std::ceil(perUnit * double(units));
  if (!(selections >= 0.0 && selections <= tuning::kMaxSelectionsPerPass)) {
    char text[320];
    std::snprintf(text, sizeof text, "%s %g: %.0f selections a pass (%g x %zu %s), more than the %.0f a pass may make", option,
                  perUnit, selections, perUnit, units, unitName, tuning::kMaxSelectionsPerPass);
    throw InputError(text);
  }
  return std::size_t(selections);
}

}  // namespace

DensityMode resolvedDensity(DensityMode asked, FitMethod method, bool pointCloudTarget) {
  if (asked != DensityMode::Auto) return asked;
  return method == FitMethod::Sdm && !pointCloudTarget ? DensityMode::Feature : DensityMode::Uniform;
}

const char* densityName(DensityMode mode) {
  switch (mode) {
    case DensityMode::Auto: return "auto";
    case DensityMode::Uniform: return "uniform";
    case DensityMode::Feature: return "feature";
    case DensityMode::Curvature: return "curvature";
  }
  return "?";
}

namespace {

// What the methods differ in, besides the steps each runs after the learning.
struct MethodTraits {
  WinnerRule winnerRule;
  bool labels;          // anchor/free labels and Psi
  bool usesAlpha;       // Psi's weight alpha; plain SOM has none
  double eta0;          // default selections per pass (x max(control points, vertices))
  int eta1;             // default restarts after foldovers
  int energySweeps;     // default energy-minimization sweeps
};

MethodTraits traitsOf(FitMethod method) {
  switch (method) {
    case FitMethod::Sdm: return {WinnerRule::SignedDistance, true, true, tuning::kSdmEta0, 0, 0};
    case FitMethod::Paper:
      return {WinnerRule::SignedDistance, true, true, tuning::kPaperEta0, tuning::kPaperEta1, tuning::kPaperEnergySweeps};
    case FitMethod::Som: return {WinnerRule::Euclidean, false, false, tuning::kPaperEta0, 0, 0};
  }
  return traitsOf(FitMethod::Sdm);
}

}  // namespace

FitParameters resolveParameters(const FitOptions& o, std::size_t templateVertices, std::size_t controlPoints) {
  const MethodTraits traits = traitsOf(o.method);
  FitParameters p{};
  p.epsStart = o.epsStart;
  p.epsEnd = o.epsEnd;
  // Part B.3: sigma counts rings, so it must grow with the mesh's resolution.
  p.sigmaStart = o.sigmaStart.value_or(tuning::kSigmaStartRings * std::sqrt(double(templateVertices) / tuning::kSigmaReferenceVertices));
  p.sigmaEnd = o.sigmaEnd;
  p.alpha = traits.usesAlpha ? o.alpha : 0.0;
  p.eta0 = o.eta0.value_or(traits.eta0);
  p.eta1 = o.eta1.value_or(traits.eta1);
  p.selectionsPerPass = boundedSelections(p.eta0, std::max(controlPoints, templateVertices),
                                          controlPoints > templateVertices ? "control points" : "vertices", "--eta0");
  if (o.finishSphereEta > 0.0) boundedSelections(o.finishSphereEta, templateVertices, "vertices", "--finish-sphere-eta");
  p.batch = o.batch;
  p.w = o.w;
  p.thetaE = o.thetaE;
  p.energySweeps = o.energySweeps > 0 ? o.energySweeps : traits.energySweeps;
  return p;
}

namespace {

// One fit in progress: what every method reads (the problem, the resolved parameters, the
// learning's inputs), the mesh as it moves, and the report as it grows.
struct FitRun {
  FitRun(const FitProblem& fitProblem, const FitOptions& fitOptions, FitBackend& fitBackend, ProgressSink& sink)
      : problem(fitProblem), options(fitOptions), backend(fitBackend), progress(sink), target(*problem.target),
        n(problem.start.size()), params(resolveParameters(options, n, target.controlPoints().size())),
        density(resolvedDensity(options.density, options.method, target.isPointCloud())), topology(n, problem.triangles) {
    params.zeta = options.zetaEdges * target.meanEdgeLength();
    params.tau = options.tauSpacings * target.meanControlSpacing();
    backend.bind(topology, problem.triangles, problem.start);
    controlGrid.build(target.controlPoints().positions, float(std::max(params.tau, 1e-12)));
    for (const ResolvedFeature& f : problem.features) {
      featurePoints.push_back(f.point);
      featureNormals.push_back(f.normal);
      features.push_back({f.vertex, std::nullopt, f.point});
    }
    weights = selectionWeights(target, options, features.size(), nullptr);
    sampler.emplace(weights);
    state.positions = problem.start;
    state.anchored.assign(n, 0);  // step 1: every vertex starts free
    const ControlPoints& control = target.controlPoints();
    state.hint.assign(n, control.faces.empty() ? 0u : control.faces[0]);
  }

  LearningContext context() const {
    return {topology, target, backend, controlGrid, *sampler, features, featurePoints, featureNormals};
  }

  const FitProblem& problem;
  const FitOptions& options;
  FitBackend& backend;
  ProgressSink& progress;
  const TargetSurface& target;
  const std::size_t n;
  FitParameters params;
  const DensityMode density;
  const MeshTopology topology;
  PointGrid controlGrid;
  std::vector<glm::vec3> featurePoints, featureNormals;
  std::vector<FeaturePair> features;
  std::vector<double> weights;  // per control point, then per feature point
  std::optional<WeightedSampler> sampler;
  LearningState state;
  std::optional<FinishReport> finish;
  nlohmann::json report;
  nlohmann::json phases = nlohmann::json::object();
};

// Steps 2-8: learning passes; with `restartOnFolds` (the paper's step 8) foldovers restart it with
// shrunken schedules (eq. 14), at most eta1 times.
void learn(FitRun& run, bool restartOnFolds) {
  const MethodTraits traits = traitsOf(run.options.method);
  LearningConfig config;
  config.winnerRule = traits.winnerRule;
  config.labels = traits.labels;
  config.selections = run.params.selectionsPerPass;
  config.batch = run.params.batch;
  config.zeta = float(run.params.zeta);
  config.tau = float(run.params.tau);
  config.alpha = float(run.params.alpha);

  const LearningContext context = run.context();
  Random random(run.options.seed);
  LearningSchedule schedule{run.params.epsStart, run.params.epsEnd, run.params.sigmaStart, run.params.sigmaEnd};
  nlohmann::json passes = nlohmann::json::array();
  const auto started = Clock::now();
  int restarts = 0;
  const float foldReach = float(tuning::kFoldRayEdges) * run.target.meanEdgeLength();
  for (;;) {
    const PassStatistics stats = runLearningPass(context, run.state, schedule, config, random, run.progress);
    nlohmann::json pass = passJson(stats);
    pass["eps"] = {schedule.epsStart, schedule.epsEnd};
    pass["sigma"] = {schedule.sigmaStart, schedule.sigmaEnd};
    if (!restartOnFolds) {
      passes.push_back(pass);
      break;
    }
    const auto folded = foldedVertices(run.topology, run.problem.triangles, run.state.positions, foldReach);
    pass["folded_vertices"] = folded.size();
    passes.push_back(pass);
    if (folded.empty() || restarts >= run.params.eta1) break;
    ++restarts;
    schedule.epsStart *= run.options.restartFactor;
    schedule.epsEnd *= run.options.restartFactor;
    schedule.sigmaStart *= run.options.restartFactor;
    schedule.sigmaEnd *= run.options.restartFactor;
  }
  run.progress.done("learning");
  run.phases["learning"] = secondsSince(started);
  run.report["learning"] = {{"passes", passes}, {"restarts", restarts}};
}

// Steps 9-10 of the paper: energy minimization until D is small enough.
void minimizeEnergy(FitRun& run) {
  const auto started = Clock::now();
  const auto colours = colourVertices(run.topology);
  std::vector<std::uint8_t> fixed(run.n, 0);
  nlohmann::json sweeps = nlohmann::json::array();
  const double edge2 = double(run.target.meanEdgeLength()) * run.target.meanEdgeLength();
  for (int s = 0; s < run.params.energySweeps; ++s) {
    const EnergySweep sweep = energySweep(run.topology, run.problem.triangles, run.target, run.backend, colours,
                                          float(run.params.w), false, fixed, run.state.positions, run.state.hint);
    sweeps.push_back({{"moved", sweep.moved}, {"D_before", sweep.dBefore}, {"D_after", sweep.dAfter}});
    run.progress.step("energy", double(s + 1) / run.params.energySweeps);
    if (sweep.dAfter / (double(run.n) * edge2) < run.params.thetaE || sweep.moved == 0) break;
  }
  run.progress.done("energy");
  run.phases["energy"] = secondsSince(started);
  run.report["energy"] = {{"sweeps", sweeps}};
}

// Onto a sphere primitive with no features and no curvature density: every turn of a sphere map
// fits it as well as another, and nothing pulls vertices off the template's own map.
bool ontoPlainSphere(const FitRun& run) {
  return run.problem.targetIsSphere && run.problem.features.empty() && run.density != DensityMode::Curvature;
}

// sdm's finish on a mesh target: the fold-free finish through the sphere maps.
void finishOnMesh(FitRun& run, TargetMapBeside& targetMap) {
  const auto started = Clock::now();
  const FitOptions& options = run.options;
  std::vector<FinishFeature> finishFeatures;
  for (const ResolvedFeature& f : run.problem.features) finishFeatures.push_back({f.vertex, f.point});
  FinishOptions finishOptions;
  // Onto a sphere the template's own sphere map, which minimizes the same distortion energy, is
  // already what the relaxation would reach (its distortion figures do not move), unless features
  // or a curvature density pull the vertices away.
  if (ontoPlainSphere(run)) finishOptions.sweeps = 0;
  if (options.finishSweeps > 0) finishOptions.sweeps = options.finishSweeps;
  if (options.finishPullSweeps >= 0) finishOptions.pullSweeps = options.finishPullSweeps;
  finishOptions.lambda = options.finishLambda;
  // The second learning is what carries a non-uniform density onto the target; with uniform
  // density it is off (docs/fitting.md, step 3).
  finishOptions.sphereEta = options.finishSphereEta >= 0.0 ? options.finishSphereEta
                                                           : (run.density == DensityMode::Curvature ? tuning::kCurvatureSphereEta : 0.0);
  finishOptions.seed = options.seed;
  finishOptions.coverageRepairRounds = options.finishCoverageRounds;
  finishOptions.refinePasses = options.finishRefinePasses;
  finishOptions.retries = options.finishRetries;
  finishOptions.retriesSideBySide = options.threads != 1;
  const TargetSphereMap map = targetMap.get(run.progress);
  finishOptions.targetMap = &map;
  if (run.problem.templateMap && run.problem.templateMap->lambda == finishOptions.lambda)
    finishOptions.templateMap = run.problem.templateMap.get();
  finishOptions.sphereSigma = std::min(run.params.sigmaStart, tuning::kSphereLearningMaxSigma);
  const std::size_t controlCount = run.target.controlPoints().size();
  const std::vector<double> controlWeights(run.weights.begin(), run.weights.begin() + std::ptrdiff_t(controlCount));
  finishOptions.selectionWeights = controlWeights;
  std::vector<double> targetDensity;
  nlohmann::json featureDensity;
  if (run.density == DensityMode::Curvature) targetDensity = curvatureDensity(run.target, options.beta);
  if (run.density == DensityMode::Feature) {
    std::vector<double> feature = featureSizeDensity(run.target, run.problem.triangles.size());
    const std::size_t denser = std::size_t(std::count_if(feature.begin(), feature.end(), [](double d) { return d > 1.0; }));
    featureDensity = {{"denser_target_vertices", denser}, {"max", *std::max_element(feature.begin(), feature.end())}};
    // Nowhere thin: exactly the uniform fit (not one with factors of 1 that differ in the last bit).
    if (denser > 0) targetDensity = std::move(feature);
  }
  // Asked for: few vertices where the target crosses itself, whatever the density elsewhere.
  std::optional<std::size_t> sparser;
  if (options.finishSparseAtCrossings) {
    std::vector<double> sparse = targetDensity.empty() ? std::vector<double>(run.target.positions().size(), 1.0) : targetDensity;
    sparser = sparseAtCrossings(run.target, run.problem.triangles.size(), sparse);
    if (*sparser > 0) targetDensity = std::move(sparse);
  }
  finishOptions.sparseAtCrossings = options.finishSparseAtCrossings;
  finishOptions.targetDensity = targetDensity;
  FinishResult finished = foldFreeFinish(run.problem.rest, run.problem.triangles, run.topology, run.state.positions,
                                         run.target, finishFeatures, finishOptions, run.progress);
  run.state.positions = std::move(finished.positions);
  run.phases["finish"] = secondsSince(started);
  run.report["finish"] = finished.report.toJson();
  if (!featureDensity.is_null()) run.report["finish"]["feature_density"] = featureDensity;
  if (sparser) run.report["finish"]["sparse_at_crossings"] = {{"target_vertices", *sparser}};
  run.finish = std::move(finished.report);
  std::fill(run.state.anchored.begin(), run.state.anchored.end(), std::uint8_t(1));
}

// sdm's finish on a point cloud, which has no faces to map onto the sphere: untangling on its
// local planes.
void finishOnCloud(FitRun& run) {
  const auto started = Clock::now();
  LearningState& state = run.state;
  tbb::parallel_for(std::size_t(0), run.n, [&](std::size_t v) {
    const TargetPoint p = run.target.closest(state.positions[v]);
    state.positions[v] = p.point;
    state.hint[v] = p.face;
  });
  std::vector<std::uint8_t> fixed(run.n, 0);
  for (const ResolvedFeature& f : run.problem.features) {
    state.positions[f.vertex] = f.point;
    state.hint[f.vertex] = run.target.closest(f.point).face;
    fixed[f.vertex] = 1;
  }
  const ReferenceShapes reference = referenceShapes(run.problem.rest, run.problem.triangles, run.target.area());
  UntangleOptions untangleOptions;
  const UntangleResult untangled = untangleOnSurface(run.topology, run.problem.triangles, run.target, reference, fixed,
                                                     state.positions, state.hint, untangleOptions, run.progress);
  run.progress.done("untangling");
  run.phases["finish"] = secondsSince(started);
  run.report["finish"] = {{"sweeps", untangled.sweeps},
                          {"inverted_before", untangled.invertedBefore},
                          {"inverted_after", untangled.invertedAfter},
                          {"seconds", untangled.seconds}};
  std::fill(state.anchored.begin(), state.anchored.end(), std::uint8_t(1));
}

// --method sdm: the learning once, then the fold-free finish. The target's sphere map depends on
// the target only: it is computed beside the learning (much of it is sequential); with one thread
// asked for, the finish computes it.
void runSdm(FitRun& run) {
  if (run.target.isPointCloud()) {
    learn(run, false);
    finishOnCloud(run);
    return;
  }
  TargetMapBeside targetMap(run.target, run.options.threads != 1);
  // Onto a sphere the learning would only choose the turn of the template's sphere map, and every
  // turn fits a sphere as well as another: the placed template's own directions give it. With
  // features the learning places them, and with curvature density its correspondences steer the
  // finish's learning on the sphere, so those run it.
  if (ontoPlainSphere(run)) {
    run.phases["learning"] = 0.0;
    run.report["learning"] = {{"passes", nlohmann::json::array()}, {"restarts", 0},
                              {"skipped", "onto a sphere, the placed template gives the turn"}};
  } else {
    learn(run, false);
  }
  finishOnMesh(run, targetMap);
}

// --method paper: the published algorithm, restarts after foldovers and energy minimization.
void runPaper(FitRun& run) {
  learn(run, true);
  minimizeEnergy(run);
}

// --method som: plain Kohonen, one pass.
void runSom(FitRun& run) { learn(run, false); }

FitOutcome conclude(FitRun& run, Clock::time_point started) {
  const FitParameters& params = run.params;
  nlohmann::json& report = run.report;
  report["method"] = methodName(run.options.method);
  report["seed"] = run.options.seed;
  report["parameters"] = {{"eps_start", params.epsStart},   {"eps_end", params.epsEnd},
                          {"sigma_start", params.sigmaStart}, {"sigma_end", params.sigmaEnd},
                          {"alpha", params.alpha},          {"eta0", params.eta0},
                          {"eta1", params.eta1},            {"selections_per_pass", params.selectionsPerPass},
                          {"batch", params.batch == 0 ? nlohmann::json("auto") : nlohmann::json(params.batch)},
                          {"zeta", params.zeta},            {"tau", params.tau},
                          {"w", params.w},                  {"theta_e", params.thetaE},
                          {"energy_sweeps", params.energySweeps},
                          {"density", densityName(run.density)},
                          {"beta", run.options.beta},       {"control_points", run.target.controlPoints().size()},
                          {"features", run.problem.features.size()}};
  run.phases["total"] = secondsSince(started);
  report["phases"] = run.phases;
  nlohmann::json kernels = nlohmann::json::object();
  for (const auto& [job, ms] : run.backend.timings()) kernels[job] = ms / 1000.0;
  report["backend"] = {{"name", run.backend.name()}, {"device", run.backend.device()}, {"kernel_seconds", kernels}};

  FitOutcome outcome;
  outcome.positions = std::move(run.state.positions);
  outcome.anchored = std::move(run.state.anchored);
  outcome.finish = std::move(run.finish);
  outcome.report = std::move(report);
  return outcome;
}

}  // namespace

FitOutcome runFit(const FitProblem& problem, const FitOptions& options, FitBackend& backend, ProgressSink& progress) {
  const auto started = Clock::now();
  const auto setupStarted = Clock::now();
  FitRun run(problem, options, backend, progress);
  run.phases["setup"] = secondsSince(setupStarted);
  switch (options.method) {
    case FitMethod::Sdm: runSdm(run); break;
    case FitMethod::Paper: runPaper(run); break;
    case FitMethod::Som: runSom(run); break;
  }
  return conclude(run, started);
}

}  // namespace sdm
