#include "fit/fitter.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>

#include "core/errors.h"
#include "fit/competitive_learning.h"
#include "fit/curvature.h"
#include "fit/energy_minimization.h"
#include "fit/feature_size.h"
#include "fit/fold_free_finish.h"
#include "fit/foldover.h"
#include "fit/surface_untangler.h"
#include "geometry/mesh_topology.h"

namespace sdm {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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
  // A feature point is drawn like twenty ordinary points, so its vertex is pulled there often.
  double mean = 0.0;
  for (std::size_t i = 0; i < control.size(); ++i) mean += weights[i];
  mean /= double(std::max<std::size_t>(control.size(), 1));
  for (std::size_t k = 0; k < featureCount; ++k) weights[control.size() + k] = 20.0 * mean;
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
// kMaxSelectionsPerPass: a negative or NaN eta0 would otherwise wrap to about 2^64.
std::size_t boundedSelections(double perUnit, std::size_t units, const char* unitName, const char* option) {
  const double selections = std::ceil(perUnit * double(units));
  if (!(selections >= 0.0 && selections <= kMaxSelectionsPerPass)) {
    char text[320];
    std::snprintf(text, sizeof text, "%s %g: %.0f selections a pass (%g x %zu %s), more than the %.0f a pass may make", option,
                  perUnit, selections, perUnit, units, unitName, kMaxSelectionsPerPass);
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

FitParameters resolveParameters(const FitOptions& o, std::size_t templateVertices, std::size_t controlPoints) {
  FitParameters p{};
  p.epsStart = o.epsStart;
  p.epsEnd = o.epsEnd;
  // Part B.3: sigma counts rings, so it must grow with the mesh's resolution.
  p.sigmaStart = o.sigmaStart.value_or(3.0 * std::sqrt(double(templateVertices) / 2562.0));
  p.sigmaEnd = o.sigmaEnd;
  p.alpha = o.method == FitMethod::Som ? 0.0 : o.alpha;
  p.eta0 = o.eta0.value_or(o.method == FitMethod::Sdm ? 1.0 : 10.0);
  p.eta1 = o.eta1.value_or(o.method == FitMethod::Paper ? 5 : 0);
  p.selectionsPerPass = boundedSelections(p.eta0, std::max(controlPoints, templateVertices),
                                          controlPoints > templateVertices ? "control points" : "vertices", "--eta0");
  if (o.finishSphereEta > 0.0) boundedSelections(o.finishSphereEta, templateVertices, "vertices", "--finish-sphere-eta");
  p.batch = o.batch;
  p.w = o.w;
  p.thetaE = o.thetaE;
  p.energySweeps = o.energySweeps > 0 ? o.energySweeps : (o.method == FitMethod::Paper ? 20 : 0);
  return p;
}

FitOutcome runFit(const FitProblem& problem, const FitOptions& options, FitBackend& backend, ProgressSink& progress) {
  const auto fitStarted = Clock::now();
  const TargetSurface& target = *problem.target;
  const ControlPoints& control = target.controlPoints();
  const std::size_t n = problem.start.size();
  FitParameters params = resolveParameters(options, n, control.size());
  const DensityMode density = resolvedDensity(options.density, options.method, target.isPointCloud());
  params.zeta = options.zetaEdges * target.meanEdgeLength();
  params.tau = options.tauSpacings * target.meanControlSpacing();

  nlohmann::json report;
  nlohmann::json phases = nlohmann::json::object();
  auto setupStarted = Clock::now();
  const MeshTopology topology(n, problem.triangles);
  backend.bind(topology, problem.triangles, problem.start);
  PointGrid controlGrid;
  controlGrid.build(control.positions, float(std::max(params.tau, 1e-12)));
  std::vector<glm::vec3> featurePoints, featureNormals;
  std::vector<FeaturePair> features;
  std::vector<std::uint8_t> fixed(n, 0);
  for (const ResolvedFeature& f : problem.features) {
    featurePoints.push_back(f.point);
    featureNormals.push_back(f.normal);
    features.push_back({f.vertex, std::nullopt, f.point});
  }
  const std::vector<double> weights = selectionWeights(target, options, features.size(), nullptr);
  // The finish's map of the target onto the sphere depends on the target only: it is computed on
  // a thread of its own while the learning runs (much of it is sequential), in silence. With one
  // thread asked for, it waits for the finish instead.
  std::future<TargetSphereMap> targetMap;
  if (options.method == FitMethod::Sdm && !target.isPointCloud())
    targetMap = std::async(options.threads == 1 ? std::launch::deferred : std::launch::async, [&target] {
      SilentProgress silent;
      return targetSphereMap(target, silent);
    });
  const WeightedSampler sampler(weights);
  const LearningContext context{topology, target, backend, controlGrid, sampler, features, featurePoints, featureNormals};
  phases["setup"] = secondsSince(setupStarted);

  LearningState state;
  state.positions = problem.start;
  state.anchored.assign(n, 0);  // step 1: every vertex starts free
  state.hint.assign(n, control.faces.empty() ? 0u : control.faces[0]);

  LearningConfig config;
  config.winnerRule = options.method == FitMethod::Som ? WinnerRule::Euclidean : WinnerRule::SignedDistance;
  config.labels = options.method != FitMethod::Som;
  config.selections = params.selectionsPerPass;
  config.batch = params.batch;
  config.zeta = float(params.zeta);
  config.tau = float(params.tau);
  config.alpha = float(params.alpha);

  Random random(options.seed);
  LearningSchedule schedule{params.epsStart, params.epsEnd, params.sigmaStart, params.sigmaEnd};
  nlohmann::json passes = nlohmann::json::array();
  const auto learningStarted = Clock::now();
  int restarts = 0;
  const float foldReach = 2.0f * target.meanEdgeLength();
  for (;;) {
    const PassStatistics stats = runLearningPass(context, state, schedule, config, random, progress);
    nlohmann::json pass = passJson(stats);
    pass["eps"] = {schedule.epsStart, schedule.epsEnd};
    pass["sigma"] = {schedule.sigmaStart, schedule.sigmaEnd};
    if (options.method == FitMethod::Paper) {
      // Step 8: foldovers restart the learning with shrunken schedules (eq. 14).
      const auto folded = foldedVertices(topology, problem.triangles, state.positions, foldReach);
      pass["folded_vertices"] = folded.size();
      passes.push_back(pass);
      if (folded.empty() || restarts >= params.eta1) break;
      ++restarts;
      schedule.epsStart *= options.restartFactor;
      schedule.epsEnd *= options.restartFactor;
      schedule.sigmaStart *= options.restartFactor;
      schedule.sigmaEnd *= options.restartFactor;
      continue;
    }
    passes.push_back(pass);
    break;
  }
  progress.done("learning");
  phases["learning"] = secondsSince(learningStarted);
  report["learning"] = {{"passes", passes}, {"restarts", restarts}};

  const auto colours = colourVertices(topology);
  if (options.method == FitMethod::Paper) {
    // Steps 9-10: energy minimization until D is small enough.
    const auto energyStarted = Clock::now();
    nlohmann::json sweeps = nlohmann::json::array();
    const double edge2 = double(target.meanEdgeLength()) * target.meanEdgeLength();
    for (int s = 0; s < params.energySweeps; ++s) {
      const EnergySweep sweep = energySweep(topology, problem.triangles, target, backend, colours, float(params.w), false,
                                            fixed, state.positions, state.hint);
      sweeps.push_back({{"moved", sweep.moved}, {"D_before", sweep.dBefore}, {"D_after", sweep.dAfter}});
      progress.step("energy", double(s + 1) / params.energySweeps);
      if (sweep.dAfter / (double(n) * edge2) < params.thetaE || sweep.moved == 0) break;
    }
    progress.done("energy");
    phases["energy"] = secondsSince(energyStarted);
    report["energy"] = {{"sweeps", sweeps}};
  }

  if (options.method == FitMethod::Sdm && !target.isPointCloud()) {
    const auto finishStarted = Clock::now();
    std::vector<FinishFeature> finishFeatures;
    for (const ResolvedFeature& f : problem.features) finishFeatures.push_back({f.vertex, f.point});
    FinishOptions finishOptions;
    if (options.finishSweeps > 0) finishOptions.sweeps = options.finishSweeps;
    if (options.finishPullSweeps >= 0) finishOptions.pullSweeps = options.finishPullSweeps;
    finishOptions.lambda = options.finishLambda;
    // The second learning is what carries a non-uniform density onto the target; with uniform
    // density it is off (docs/fitting.md, step 3).
    finishOptions.sphereEta = options.finishSphereEta >= 0.0 ? options.finishSphereEta
                                                             : (density == DensityMode::Curvature ? 4.0 : 0.0);
    finishOptions.seed = options.seed;
    finishOptions.coverageRepairRounds = options.finishCoverageRounds;
    finishOptions.refinePasses = options.finishRefinePasses;
    finishOptions.retries = options.finishRetries;
    const TargetSphereMap map = targetMap.get();
    finishOptions.targetMap = &map;
    finishOptions.sphereSigma = std::min(params.sigmaStart, 4.0);  // the start is already laid out globally
    const std::vector<double> controlWeights(weights.begin(), weights.begin() + std::ptrdiff_t(control.size()));
    finishOptions.selectionWeights = controlWeights;
    std::vector<double> targetDensity;
    nlohmann::json featureDensity;
    if (density == DensityMode::Curvature) targetDensity = curvatureDensity(target, options.beta);
    if (density == DensityMode::Feature) {
      std::vector<double> feature = featureSizeDensity(target, problem.triangles.size());
      const std::size_t denser = std::size_t(std::count_if(feature.begin(), feature.end(), [](double d) { return d > 1.0; }));
      featureDensity = {{"denser_target_vertices", denser}, {"max", *std::max_element(feature.begin(), feature.end())}};
      // Nowhere thin: exactly the uniform fit (not one with factors of 1 that differ in the last bit).
      if (denser > 0) targetDensity = std::move(feature);
    }
    finishOptions.targetDensity = targetDensity;
    FinishResult finished = foldFreeFinish(problem.rest, problem.triangles, topology, state.positions, target,
                                           finishFeatures, finishOptions, progress);
    state.positions = std::move(finished.positions);
    phases["finish"] = secondsSince(finishStarted);
    report["finish"] = finished.report;
    if (!featureDensity.is_null()) report["finish"]["feature_density"] = featureDensity;
    report["finish"]["parameters"] = {{"sweeps", finishOptions.sweeps},
                                      {"pull_sweeps", finishOptions.pullSweeps},
                                      {"lambda", finishOptions.lambda},
                                      {"sphere_eta", finishOptions.sphereEta},
                                      {"flip_repair_rounds", finishOptions.flipRepairRounds},
                                      {"coverage_repair_rounds", finishOptions.coverageRepairRounds},
                                      {"refine_passes", finishOptions.refinePasses},
                                      {"retries", finishOptions.retries}};
    std::fill(state.anchored.begin(), state.anchored.end(), std::uint8_t(1));
  } else if (options.method == FitMethod::Sdm) {
    // A point cloud has no faces to map onto the sphere: untangle on its local planes instead.
    const auto finishStarted = Clock::now();
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
      const TargetPoint p = target.closest(state.positions[v]);
      state.positions[v] = p.point;
      state.hint[v] = p.face;
    });
    for (const ResolvedFeature& f : problem.features) {
      state.positions[f.vertex] = f.point;
      state.hint[f.vertex] = target.closest(f.point).face;
      fixed[f.vertex] = 1;
    }
    const ReferenceShapes reference = referenceShapes(problem.rest, problem.triangles, target.area());
    UntangleOptions untangleOptions;
    const UntangleResult untangled = untangleOnSurface(topology, problem.triangles, target, reference, fixed,
                                                       state.positions, state.hint, untangleOptions, progress);
    progress.done("untangling");
    phases["finish"] = secondsSince(finishStarted);
    report["finish"] = {{"sweeps", untangled.sweeps},
                        {"inverted_before", untangled.invertedBefore},
                        {"inverted_after", untangled.invertedAfter},
                        {"seconds", untangled.seconds}};
    std::fill(state.anchored.begin(), state.anchored.end(), std::uint8_t(1));
  }

  report["method"] = methodName(options.method);
  report["seed"] = options.seed;
  report["parameters"] = {{"eps_start", params.epsStart},   {"eps_end", params.epsEnd},
                          {"sigma_start", params.sigmaStart}, {"sigma_end", params.sigmaEnd},
                          {"alpha", params.alpha},          {"eta0", params.eta0},
                          {"eta1", params.eta1},            {"selections_per_pass", params.selectionsPerPass},
                          {"batch", params.batch == 0 ? nlohmann::json("auto") : nlohmann::json(params.batch)},
                          {"zeta", params.zeta},            {"tau", params.tau},
                          {"w", params.w},                  {"theta_e", params.thetaE},
                          {"energy_sweeps", params.energySweeps},
                          {"density", densityName(density)},
                          {"beta", options.beta},           {"control_points", control.size()},
                          {"features", problem.features.size()}};
  phases["total"] = secondsSince(fitStarted);
  report["phases"] = phases;
  nlohmann::json kernels = nlohmann::json::object();
  for (const auto& [job, ms] : backend.timings()) kernels[job] = ms / 1000.0;
  report["backend"] = {{"name", backend.name()}, {"device", backend.device()}, {"kernel_seconds", kernels}};

  FitOutcome outcome;
  outcome.positions = std::move(state.positions);
  outcome.anchored = std::move(state.anchored);
  outcome.report = std::move(report);
  return outcome;
}

}  // namespace sdm
