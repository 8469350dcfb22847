#include "fit/fold_free_finish.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "core/stopwatch.h"
#include "geometry/best_rotation.h"
#include "param/sphere_embedding.h"
#include "param/spherical_atlas.h"

namespace sdm {
namespace {


FinishParameters parametersOf(const FinishOptions& o) {
  return {o.sweeps, o.pullSweeps, o.lambda, o.sphereEta, o.flipRepairRounds, o.coverageRepairRounds, o.refinePasses, o.retries};
}

struct AttemptOutcome {
  LiftedMesh mesh;
  FinishAttempt stages;
};

// Progress of attempts run side by side: one at a time into the fit's sink; an attempt whose
// result is no longer needed is stopped at its next step.
class SharedProgress final : public ProgressSink {
 public:
  struct Dropped {};
  SharedProgress(ProgressSink& sink, std::mutex& lock, const std::atomic<bool>* drop = nullptr)
      : sink_(sink), lock_(lock), drop_(drop) {}
  void step(const std::string& phase, double fraction, double rate, const char* unit) override {
    if (drop_ && drop_->load()) throw Dropped{};
    const std::lock_guard<std::mutex> hold(lock_);
    sink_.step(phase, fraction, rate, unit);
  }
  void done(const std::string& phase) override {
    const std::lock_guard<std::mutex> hold(lock_);
    sink_.done(phase);
  }

 private:
  ProgressSink& sink_;
  std::mutex& lock_;
  const std::atomic<bool>* drop_;
};

// One attempt, every stage from the turn on.
AttemptOutcome attemptFrom(const FinishProblem& problem, std::span<const glm::dvec3> startMap, const glm::dmat3& turn,
                           const Correspondences& correspondences, const SphereLearningInputs& learning,
                           ProgressSink& progress) {
  AttemptOutcome out;
  FinishAttempt& s = out.stages;
  ReferenceShapes reference;
  s.start = startOnSphere(problem, startMap, turn, learning, out.mesh, progress);
  s.relax = relaxOnTarget(problem, correspondences, out.mesh, reference, progress);
  s.features = placeFeatures(problem, correspondences, reference, out.mesh, progress);
  s.repairs = repairLifted(problem, s.features.pinned, out.mesh, progress);
  progress.done("relaxing");
  return out;
}

// Where an attempt starts: sphere positions, the turn applied to them, and the correspondences its
// relaxation is pulled toward.
struct AttemptStart {
  std::span<const glm::dvec3> map;
  glm::dmat3 turn{1.0};
  const Correspondences* pull = nullptr;
};

// Attempts `first` and `second` side by side. The second is what a retry after
// the first would compute; it is dropped (nullopt) when the first leaves no bad face.
std::pair<AttemptOutcome, std::optional<AttemptOutcome>> twoAttempts(const FinishProblem& problem, const AttemptStart& first,
                                                                      const AttemptStart& second,
                                                                      const SphereLearningInputs& learning,
                                                                      ProgressSink& progress) {
  std::mutex lock;
  std::atomic<bool> dropSecond{false};
  std::optional<AttemptOutcome> later;
  std::exception_ptr laterError;
  std::thread beside([&] {
    SharedProgress sink(progress, lock, &dropSecond);
    try {
      later = attemptFrom(problem, second.map, second.turn, *second.pull, learning, sink);
    } catch (const SharedProgress::Dropped&) {
    } catch (...) {
      laterError = std::current_exception();
    }
  });
  SharedProgress sink(progress, lock);
  std::optional<AttemptOutcome> now;
  try {
    now = attemptFrom(problem, first.map, first.turn, *first.pull, learning, sink);
  } catch (...) {
    dropSecond = true;
    beside.join();
    throw;
  }
  if (now->stages.repairs.badFaces() == 0) dropSecond = true;
  beside.join();
  if (dropSecond) return {std::move(*now), std::nullopt};
  if (laterError) std::rethrow_exception(laterError);
  return {std::move(*now), std::move(later)};
}

// A template that already lies on the target (a fit fitted again, a template made close to its
// scan) starts where it is: its own positions, taken to their closest target points and onto the
// target's sphere, when every vertex lies within tuning::kOnTargetStartShare of the target and no
// face turns over on the sphere. Those points are then also the correspondences the relaxation
// is pulled toward, so that the template keeps its own correspondence.
std::optional<Correspondences> onTargetStart(const FinishProblem& problem) {
  const float reach = float(tuning::kOnTargetStartShare * problem.target.diagonal());
  std::atomic<bool> far{false};
  tbb::parallel_for(std::size_t(0), problem.rest.size(), [&](std::size_t v) {
    if (!far.load(std::memory_order_relaxed) && problem.target.closest(problem.rest[v]).distance > reach) far = true;
  });
  if (far) return std::nullopt;
  Correspondences own = learnedCorrespondences(problem, problem.rest);
  if (countInvertedOnSphere(own.onSphere, problem.triangles) > 0) return std::nullopt;
  return own;
}

}  // namespace

FinishResult foldFreeFinish(std::span<const glm::vec3> rest, std::span<const glm::uvec3> triangles,
                            const MeshTopology& topology, std::span<const glm::vec3> learned, const TargetSurface& target,
                            std::span<const FinishFeature> features, const FinishOptions& options, ProgressSink& progress) {
  const auto started = Clock::now();
  FinishResult result;
  FinishReport& report = result.report;
  report.parameters = parametersOf(options);
  report.sparseAtCrossings = options.sparseAtCrossings;

  // 1. Sphere maps. The fitter usually has the target's ready (computed while the learning ran).
  const TargetSphereMap computed = options.targetMap ? TargetSphereMap{} : targetSphereMap(target, progress);
  const TargetSphereMap& map = options.targetMap ? *options.targetMap : computed;
  report.targetMap = {map.radial, tuning::kTargetMapLambda, map.seconds};
  report.targetMapAlongsideLearning = options.targetMap != nullptr;
  const SphericalAtlas atlas(target.positions(), target.vertexNormals(), target.triangles(), map.sphere);
  const FinishProblem problem{rest, triangles, topology, target, atlas, features, options};

  // 2. The learning's correspondences on the target's sphere.
  const Correspondences correspondences = learnedCorrespondences(problem, learned);
  // A batch computes the template's map once for all its fits (it depends on the template only).
  const TemplateSphereMap computedOwn =
      options.templateMap ? TemplateSphereMap{} : templateSphereMap(rest, triangles, options.lambda, progress);
  const TemplateSphereMap& own = options.templateMap ? *options.templateMap : computedOwn;
  report.templateMap = {own.radial, own.lambda, own.seconds};
  report.templateMapShared = options.templateMap != nullptr;

  // 3. The turn of the template's map that best matches the correspondences; feature vertices
  // dominate it, so that a consistent set of features is nearly met at once.
  std::vector<double> turnWeights(rest.size(), 1.0);
  for (const FinishFeature& f : features) turnWeights[f.vertex] = double(rest.size());
  const glm::dmat3 turn = bestRotation(own.sphere, correspondences.onSphere, turnWeights);
  const SphereLearningInputs learning = sphereLearningInputs(problem, correspondences);

  // 3-6, and again from the turn tilted a little while faces are left flipped or crossing; the
  // attempt with the fewest is kept (which faces are left turns on small differences).
  const std::optional<Correspondences> onTarget = onTargetStart(problem);
  report.startedOnTarget = onTarget.has_value();
  std::vector<AttemptStart> starts = {onTarget ? AttemptStart{onTarget->onSphere, glm::dmat3(1.0), &*onTarget}
                                               : AttemptStart{own.sphere, turn, &correspondences}};
  for (int k = 1; k <= options.retries; ++k) starts.push_back({own.sphere, tilted(turn, options.seed, k), &correspondences});
  std::optional<AttemptOutcome> best;
  auto consider = [&](AttemptOutcome&& next) {
    report.badFacesPerAttempt.push_back(next.stages.repairs.badFaces());
    if (!best || next.stages.repairs.badFaces() < best->stages.repairs.badFaces()) best = std::move(next);
  };
  for (std::size_t i = 0; i < starts.size() && (!best || best->stages.repairs.badFaces() > 0);) {
    // The first attempt runs alone: most fits need no retry, and one beside it would slow it.
    if (options.retriesSideBySide && i > 0 && i + 1 < starts.size()) {
      auto [next, after] = twoAttempts(problem, starts[i], starts[i + 1], learning, progress);
      consider(std::move(next));
      if (after) consider(std::move(*after));
      i += 2;
    } else {
      consider(attemptFrom(problem, starts[i].map, starts[i].turn, *starts[i].pull, learning, progress));
      ++i;
    }
  }
  report.chosen = std::move(best->stages);

  const std::size_t n = rest.size();
  result.positions.resize(n);
  for (std::size_t v = 0; v < n; ++v) result.positions[v] = glm::vec3(best->mesh.surface[v]);
  // Constraints come first: a feature that could not be placed without turning a face over is
  // put on its point anyway (the report counts these).
  for (const FinishFeature& f : features) {
    if (report.chosen.features.pinned[f.vertex]) continue;
    result.positions[f.vertex] = target.closest(f.point).point;
    ++report.featuresForced;
  }
  // Where faces are left bad, whether the target crosses itself there.
  if (report.chosen.repairs.badFaces() > 0 && report.chosen.repairs.flips)
    report.targetCrossings = crossingsNear(target, result.positions, triangles, report.chosen.repairs.flips->remaining);
  // On a primitive, the exact surface (the lift lies on its tessellation).
  if (target.isExact())
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) { result.positions[v] = target.closest(result.positions[v]).point; });
  report.seconds = secondsSince(started);
  return result;
}

}  // namespace sdm
