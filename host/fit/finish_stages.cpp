#include "fit/finish_stages.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <utility>

#include "core/stopwatch.h"
#include "core/tuning.h"
#include "fit/fold_free_finish.h"
#include "fit/local_refinement.h"
#include "param/progressive_embedding.h"
#include "param/sphere_embedding.h"

namespace sdm {
namespace {

using glm::dvec3;

LiftedRelaxOptions relaxOptions(const FinishOptions& options) {
  LiftedRelaxOptions relax;
  relax.lambda = options.lambda;
  return relax;
}

// The flip repair's passes summed into one result: the first pass's counts before, the last
// pass's after.
void addFlipPass(std::optional<FlipRepairResult>& total, const FlipRepairResult& pass) {
  if (!total) {
    total = FlipRepairResult{};
    total->flippedBefore = pass.flippedBefore, total->intersectingBefore = pass.intersectingBefore;
  }
  total->flippedAfter = pass.flippedAfter, total->intersectingAfter = pass.intersectingAfter;
  total->remaining = pass.remaining;
  total->moves += pass.moves, total->rounds += pass.rounds, total->seconds += pass.seconds;
  total->passedOver += pass.passedOver;
}

void addCoveragePass(std::optional<CoverageRepairResult>& total, const CoverageRepairResult& pass) {
  if (!total) {
    total = CoverageRepairResult{};
    total->samples = pass.samples, total->uncoveredBefore = pass.uncoveredBefore;
  }
  total->uncoveredAfter = pass.uncoveredAfter;
  total->moves += pass.moves, total->rounds += pass.rounds, total->seconds += pass.seconds;
}

}  // namespace

Correspondences learnedCorrespondences(const FinishProblem& problem, std::span<const glm::vec3> learned) {
  const std::size_t n = problem.rest.size();
  Correspondences out;
  out.onSphere.resize(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
    const TargetPoint p = problem.target.closest(learned[v]);
    out.onSphere[v] = problem.atlas.toSphere(p.face, dvec3(p.bary));
  });
  out.pullBoost.assign(n, 1.0);
  for (const FinishFeature& f : problem.features) {
    const TargetPoint p = problem.target.closest(f.point);
    out.onSphere[f.vertex] = problem.atlas.toSphere(p.face, dvec3(p.bary));
    out.pullBoost[f.vertex] = tuning::kFeaturePullBoost;
  }
  return out;
}

ReferenceShapes referenceAt(const FinishProblem& problem, const LiftedMesh& mesh) {
  const std::span<const double> density = problem.options.targetDensity;
  if (density.empty()) return referenceShapes(problem.rest, problem.triangles, problem.target.area());
  auto densityAt = [&](const AtlasPoint& p) {
    const glm::uvec3 t = problem.target.triangles()[p.face];
    return p.bary.x * density[t.x] + p.bary.y * density[t.y] + p.bary.z * density[t.z];
  };
  std::vector<double> factor(problem.triangles.size());
  for (std::size_t f = 0; f < problem.triangles.size(); ++f) {
    const glm::uvec3 t = problem.triangles[f];
    const double d = (densityAt(mesh.at[t.x]) + densityAt(mesh.at[t.y]) + densityAt(mesh.at[t.z])) / 3.0;
    factor[f] = 1.0 / std::max(d, 1e-6);
  }
  return referenceShapes(problem.rest, problem.triangles, problem.target.area(), factor);
}

SphereLearningInputs sphereLearningInputs(const FinishProblem& problem, const Correspondences& correspondences) {
  SphereLearningInputs in;
  in.options.selections = std::size_t(problem.options.sphereEta * double(problem.rest.size()));
  in.options.sigmaStart = problem.options.sphereSigma;
  in.options.seed = problem.options.seed;
  if (in.options.selections == 0) return in;
  const ControlPoints& control = problem.target.controlPoints();
  in.points.resize(control.size());
  tbb::parallel_for(std::size_t(0), control.size(), [&](std::size_t i) {
    const TargetPoint p = problem.target.closest(control.positions[i]);
    in.points[i] = problem.atlas.toSphere(p.face, dvec3(p.bary));
  });
  for (const FinishFeature& f : problem.features) in.features.push_back({f.vertex, correspondences.onSphere[f.vertex]});
  return in;
}

StartStage startOnSphere(const FinishProblem& problem, std::span<const dvec3> templateMap, const glm::dmat3& turn,
                         const SphereLearningInputs& learning, LiftedMesh& mesh, ProgressSink& progress) {
  const std::size_t n = problem.rest.size();
  StartStage out;
  mesh.sphere.resize(n);
  for (std::size_t v = 0; v < n; ++v) mesh.sphere[v] = glm::normalize(turn * templateMap[v]);
  // The learning again, on the sphere, where every move keeps the faces positive: it carries the
  // template's vertices to where the target's control points are.
  if (learning.options.selections > 0)
    out.learning = learnOnSphere(problem.topology, problem.triangles, mesh.sphere, learning.points,
                                 problem.options.selectionWeights, learning.features, learning.options, progress);
  out.invertedOnSphere = countInvertedOnSphere(mesh.sphere, problem.triangles);
  mesh.at.resize(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) { mesh.at[v] = problem.atlas.locateAnywhere(mesh.sphere[v]); });
  liftAll(problem.atlas, mesh);
  return out;
}

RelaxStage relaxOnTarget(const FinishProblem& problem, const Correspondences& correspondences, LiftedMesh& mesh,
                         ReferenceShapes& reference, ProgressSink& progress) {
  const FinishOptions& options = problem.options;
  RelaxStage out;
  LiftedRelaxOptions relax = relaxOptions(options);
  // No sweeps (onto a sphere): the template's own map is the relaxed start already; the
  // reference shapes are still what the repairs keep.
  if (options.sweeps == 0) reference = referenceAt(problem, mesh);
  // In rounds, so that the reference sizes follow the faces as they move over the target.
  for (int done = 0; done < options.sweeps; done += tuning::kRelaxRoundSweeps) {
    reference = referenceAt(problem, mesh);
    if (done == 0 && !options.targetDensity.empty()) {
      const auto [lo, hi] = std::minmax_element(reference.area.begin(), reference.area.end());
      out.referenceAreaRange = std::pair(*lo, *hi);
    }
    relax.sweeps = std::min(tuning::kRelaxRoundSweeps, options.sweeps - done);
    relax.pullSweeps = std::max(0, options.pullSweeps - done);
    const LiftedRelaxResult round = relaxLifted(problem.atlas, problem.topology, problem.triangles, reference, {},
                                                correspondences.onSphere, correspondences.pullBoost, mesh, relax, progress);
    out.relaxed.sweeps += round.sweeps;
    out.relaxed.seconds += round.seconds;
    out.relaxed.invertedOnSphere = round.invertedOnSphere;
  }
  return out;
}

FeatureStage placeFeatures(const FinishProblem& problem, const Correspondences& correspondences,
                           const ReferenceShapes& reference, LiftedMesh& mesh, ProgressSink& progress) {
  FeatureStage out;
  out.pinned.assign(problem.rest.size(), 0);
  std::vector<double> boost = correspondences.pullBoost;
  LiftedRelaxOptions relax = relaxOptions(problem.options);
  relax.sweeps = tuning::kRelaxRoundSweeps;
  relax.pullSweeps = 0;
  for (; out.rounds < tuning::kFeatureRounds && !problem.features.empty(); ++out.rounds) {
    bool all = true;
    for (const FinishFeature& f : problem.features) {
      if (out.pinned[f.vertex]) continue;
      const dvec3 before = mesh.sphere[f.vertex];
      mesh.sphere[f.vertex] = correspondences.onSphere[f.vertex];
      bool positive = true;
      for (std::uint32_t face : problem.topology.faces(f.vertex)) {
        const glm::uvec3 t = problem.triangles[face];
        positive = positive && clearlyPositiveOnSphere(mesh.sphere[t.x], mesh.sphere[t.y], mesh.sphere[t.z]);
      }
      if (positive) {
        out.pinned[f.vertex] = 1;
        mesh.at[f.vertex] = problem.atlas.locateAnywhere(mesh.sphere[f.vertex]);
      } else {
        mesh.sphere[f.vertex] = before;
        all = false;
      }
    }
    if (all) break;
    for (double& b : boost) b = b > 1.0 ? b * tuning::kFeaturePullGrowth : b;
    relaxLifted(problem.atlas, problem.topology, problem.triangles, reference, out.pinned, correspondences.onSphere, boost,
                mesh, relax, progress);
  }
  liftAll(problem.atlas, mesh);
  return out;
}

RepairStage repairLifted(const FinishProblem& problem, std::span<const std::uint8_t> pinned, LiftedMesh& mesh,
                         ProgressSink& progress) {
  const FinishOptions& options = problem.options;
  const std::size_t n = problem.rest.size();
  RepairStage out;
  FlipRepairMemo flipMemo;  // what the last flip repair left, so the next measures only what moved
  auto repairFlipsOnce = [&](RepairMoves moves = RepairMoves::onSphere) {
    addFlipPass(out.flips, repairFlips(problem.atlas, problem.topology, problem.triangles, problem.target, pinned, mesh,
                                       options.flipRepairRounds, moves, &progress, RetriedStars::skipUnchanged, &flipMemo));
  };
  auto coveragePass = [&](std::span<const std::uint8_t> held, bool farPoints) {
    CoverageRepairOptions coverageOptions;
    coverageOptions.rounds = options.coverageRepairRounds;
    coverageOptions.seed = options.seed;
    coverageOptions.progress = &progress;
    coverageOptions.farPoints = farPoints;
    return repairCoverage(problem.atlas, problem.topology, problem.triangles, problem.target, held, mesh, coverageOptions);
  };
  auto repairCoverageOnce = [&](std::span<const std::uint8_t> held) {
    const CoverageRepairResult pass = coveragePass(held, false);
    addCoveragePass(out.coverage, pass);
    return pass.moves;
  };
  const bool flipsOn = options.flipRepairRounds > 0, coverageOn = options.coverageRepairRounds > 0;
  // Faces still flipped or intersecting: their vertices move on the sphere (faces kept positive)
  // to where the faces around them agree with the target and cross no other. Parts of the target
  // that no face comes near (tips of thin parts) and faces that stand off it: the vertices around
  // them move to close the gap, no face getting more flipped or crossing more. The flip repair
  // then looks again where those moves opened room.
  if (flipsOn) repairFlipsOnce();
  if (coverageOn && repairCoverageOnce(pinned) > 0 && flipsOn) repairFlipsOnce();
  if (!flipsOn) return out;

  // Faces still bad where the template is too coarse for the target: smaller faces around them,
  // tried in several combinations of region, shrink and sweeps; a pass is kept only if it leaves
  // fewer bad faces.
  RefinementStage& refinement = out.refinement.emplace();
  std::vector<std::uint8_t> refined(n, 0);  // vertices that kept passes moved
  const auto refineStarted = Clock::now();
  for (int pass = 0; pass < options.refinePasses && !out.flips->remaining.empty(); ++pass) {
    const LocalRefinement local = refinementForPass(pass);
    if (local.sweeps > tuning::kRefineSweeps && out.badFaces() > tuning::kRefineLongPassMaxBadFaces) break;
    const LiftedMesh before = mesh;
    const FlipRepairResult kept = *out.flips;
    const std::vector<std::uint8_t> region =
        refineAround(problem.atlas, problem.topology, problem.triangles, referenceAt(problem, mesh), out.flips->remaining,
                     pinned, local, relaxOptions(options), mesh, progress);
    repairFlipsOnce();
    ++refinement.passes;
    if (out.badFaces() < kept.flippedAfter + kept.intersectingAfter) {
      ++refinement.kept;
      for (std::size_t v = 0; v < n; ++v) refined[v] |= region[v];
    } else {
      mesh = before;
      out.flips->flippedAfter = kept.flippedAfter, out.flips->intersectingAfter = kept.intersectingAfter;
      out.flips->remaining = kept.remaining;
    }
  }
  refinement.seconds = secondsSince(refineStarted);
  // The refinement's relaxation may have drawn vertices off tips again: the coverage repair
  // looks again there.
  if (refinement.kept > 0 && coverageOn) {
    std::vector<std::uint8_t> held(n);
    for (std::size_t v = 0; v < n; ++v) held[v] = !refined[v] || pinned[v];
    if (repairCoverageOnce(held) > 0) repairFlipsOnce();
  }
  // Faces with points beyond the coverage distance, most often slivers across a gap of the target
  // (they set the fit's max distance, and their own small area hardly weighs them above): their
  // vertices move as in the coverage repair, such points weighing as much as large faces. The
  // moves add no bad face; the flip repair counts again since they may mend some.
  if (coverageOn) {
    out.farPoints = coveragePass(pinned, true);
    if (out.farPoints->moves > 0) repairFlipsOnce();
  }
  // Last, faces the sphere's moves could not mend (a long face across a sharp rim, a sliver along
  // a thin sheet): their vertices may move anywhere on the target near their ring.
  if (!out.flips->remaining.empty()) {
    const FlipRepairResult kept = *out.flips;
    repairFlipsOnce(RepairMoves::onSurface);
    out.surface = SurfaceRepairStage{kept.flippedAfter,        kept.intersectingAfter,  out.flips->flippedAfter,
                                     out.flips->intersectingAfter, out.flips->moves - kept.moves,
                                     out.flips->seconds - kept.seconds};
  }
  return out;
}

}  // namespace sdm
