// sdm fit TEMPLATE TARGET -o OUT: fit a template mesh onto a target surface.
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "commands.h"
#include "fit_preview.h"
#include "option_ranges.h"
#include "output_checks.h"
#include "progress_sinks.h"
#include "core/errors.h"
#include "core/tuning.h"
#include "eval/quality.h"
#include "io/atomic_file.h"
#include "io/attribute_loss.h"
#include "io/input/read_error.h"
#include "io/mesh_io.h"
#include "pipeline/fit_job.h"
#include "vulkan/backend_factory.h"

namespace sdm::cli {
namespace {

struct FitCommandOptions {
  FitRequest request;
  std::string output, report, method = "sdm", density = "auto", placement = "auto";
  std::string preview, progress = "auto", writeTarget;
  std::string backend = "auto", device;
};

FitMethod parseMethod(const std::string& text) {
  if (text == "sdm") return FitMethod::Sdm;
  if (text == "paper") return FitMethod::Paper;
  if (text == "som") return FitMethod::Som;
  throw InputError("--method: unknown method '" + text + "' (sdm, paper or som)");
}

}  // namespace

void addFitCommand(CLI::App& app) {
  auto o = std::make_shared<FitCommandOptions>();
  FitOptions& f = o->request.options;
  CLI::App* command = app.add_subcommand("fit", "Fit TEMPLATE onto TARGET keeping the template's connectivity");
  command->add_option("TEMPLATE", o->request.templateInput, "Template mesh file or primitive (sphere, sphere:L5, humanoid, ...)")->required();
  command->add_option("TARGET", o->request.targetInput, "Target: a mesh file (closed, open, holed or dirty), a point cloud (with or without normals) or a primitive")->required();
  command->add_option("-o,--output", o->output, "Fitted mesh (the template's content with new positions)")->required();
  command->add_option("--report", o->report, "Write a JSON report: inputs, parameters, times, quality");
  command->add_option("--seed", f.seed, "Random seed (same seed, same result on the same backend)")->check(within(ranges::kSeed));
  command->add_option("--method", o->method, "sdm (default, fold-free), paper (as published) or som (plain Kohonen)");
  command->add_option("--batch", f.batch, "Selections per batch (1 = the paper's sequential order; default 0: automatic)")
      ->check(within(ranges::kBatch));
  command->add_option("--threads", f.threads, "Worker threads (default 0: all cores)")->check(within(ranges::kThreads));
  command->add_option("--backend", o->backend, "auto (a Vulkan GPU when there is one, else the CPU), cpu or vulkan");
  command->add_option("--device", o->device, "Vulkan device by index or part of its name (see `sdm devices`)");
  command->add_option("--features", o->request.featuresFile, "Feature constraints (JSON: template vertex -> target vertex or point)");
  command->add_option("--density", o->density,
                      "Vertex density: auto (feature for --method sdm, else uniform), uniform, feature (more vertices where "
                      "the target is thinner than the faces; sdm only) or curvature (eq. 19)");
  command->add_option("--beta", f.beta, "Curvature density floor beta (eq. 19)")->capture_default_str()->check(within(ranges::kBeta));
  command->add_option("--target-points", f.targetPoints, "Resample the target with N control points (default 0: its vertices)")
      ->check(within(ranges::kTargetPoints));
  command->add_option("--placement", o->placement, "auto (template encloses target / primitive placed in template) or none");
  command->add_option("--primitive-scale", o->request.primitiveFraction,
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
  command->add_option("--write-target", o->writeTarget,
                      "Also write the surface the fit ran on: a primitive target as tessellated and placed, or a file "
                      "target's closed proxy");
  command->add_option("--preview", o->preview, "Write a PNG: the template as placed | the fit | the fit coloured by error");
  command->add_option("--progress", o->progress, "Progress on stderr: auto (a line on a terminal, else nothing), json (JSON lines) or none");
  command->add_flag("--verbose", f.verbose, "More log lines");
  command->callback([o] {
    FitRequest& request = o->request;
    requireWritableMeshFormat(o->output);
    if (!o->preview.empty()) checkPreviewPath(o->preview);
    if (!o->writeTarget.empty()) requireWritableMeshFormat(o->writeTarget);
    checkOutputs({{"-o", o->output}, {"--report", o->report}, {"--preview", o->preview}, {"--write-target", o->writeTarget}},
                 {{"TEMPLATE", request.templateInput}, {"TARGET", request.targetInput}, {"--features", request.featuresFile}});
    const std::unique_ptr<ProgressSink> progress = makeProgressSink(o->progress);
    request.options.method = parseMethod(o->method);
    if (o->density == "auto") request.options.density = DensityMode::Auto;
    else if (o->density == "uniform") request.options.density = DensityMode::Uniform;
    else if (o->density == "feature") request.options.density = DensityMode::Feature;
    else if (o->density == "curvature") request.options.density = DensityMode::Curvature;
    else throw InputError("--density: unknown mode '" + o->density + "' (auto, uniform, feature or curvature)");
    if (request.options.density == DensityMode::Feature && request.options.method != FitMethod::Sdm)
      throw InputError("--density feature acts in the fold-free finish, which only --method sdm has");
    if (o->placement == "auto") request.placement = PlacementMode::Auto;
    else if (o->placement == "none") request.placement = PlacementMode::None;
    else throw InputError("--placement: unknown mode '" + o->placement + "' (auto or none)");

    const int threads = request.options.threads > 0 ? request.options.threads : int(std::thread::hardware_concurrency());
    tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, std::size_t(std::max(threads, 1)));
    std::string backendDescription;
    const std::unique_ptr<FitBackend> backend = makeBackend(o->backend, o->device, threads, backendDescription);
    const auto started = std::chrono::steady_clock::now();
    PreparedFit prepared = prepareFit(request);
    // The counts the options derive from the mesh sizes (selections a pass) are bounded now,
    // before anything is allocated for them; runFit resolves them again.
    resolveParameters(request.options, prepared.problem.start.size(), prepared.target->controlPoints().size());
    // Said only once the inputs passed their checks: a refusal stays one line.
    std::fprintf(stderr, "sdm fit: backend %s\n", backendDescription.c_str());
    FitOutcome outcome = runFit(prepared.problem, request.options, *backend, *progress);
    const nlohmann::json onData = moveOntoData(prepared, outcome.positions);
    if (!onData.is_null()) outcome.report["onto_data"] = onData;
    const Mesh result = fittedMesh(prepared, outcome.positions);
    writeMesh(result, o->output);
    const std::string leftOut = attributesLeftOutLine(result, displayPath(o->output), formatFromPath(o->output));
    if (!leftOut.empty()) std::fprintf(stderr, "sdm fit: %s\n", leftOut.c_str());
    const double fitSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const auto evalStarted = std::chrono::steady_clock::now();
    QualityOptions qualityOptions;
    qualityOptions.seed = request.options.seed;
    const std::optional<DataReference> data = prepared.dataReference();
    const QualityReport quality = evaluateQuality(outcome.positions, prepared.problem.triangles, *prepared.target,
                                                  qualityOptions, prepared.problem.rest, data ? &*data : nullptr);
    const double evalSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - evalStarted).count();
    const double diagonal = std::max(quality.targetDiagonal, 1e-30);
    std::fprintf(stderr,
                 "sdm fit: wrote %s (%zu vertices) in %.2f s: %zu flipped faces, %zu self-intersecting pairs, coverage %.2f %%, "
                 "distance p95 %.3f %% max %.3f %% of the diagonal%s\n",
                 o->output.c_str(), result.vertexCount(), fitSeconds, quality.flippedFaces, quality.selfIntersectingPairs,
                 100.0 * quality.coverage, 100.0 * quality.outputToTarget.p95 / diagonal,
                 100.0 * quality.outputToTarget.max / diagonal,
                 quality.measuredAgainstData
                     ? (" (against the data; " + std::to_string(quality.verticesWithoutData) + " vertices over no data)").c_str()
                     : "");
    const double seconds = fitSeconds;
    if (!o->report.empty()) {
      nlohmann::json report = outcome.report;
      report["inputs"] = prepared.inputs;
      if (prepared.inputs["target"].contains("preparation"))
        report["phases"]["target_preparation"] = prepared.inputs["target"]["preparation"]["seconds"];
      report["output"] = o->output;
      report["backend"]["selected"] = backendDescription;
      report["quality"] = quality.toJson();
      report["quality"]["seconds"] = evalSeconds;
      // Which faces are left bad, by index, so a user can find them without measuring again.
      report["quality"]["flipped_face_list"] = quality.flippedFaceList;
      report["quality"]["self_intersecting_pair_list"] = quality.selfIntersectingPairList;
      report["wall_seconds"] = seconds;
      rusage usage{};
      getrusage(RUSAGE_SELF, &usage);
      report["peak_memory_mb"] = double(usage.ru_maxrss) / 1024.0;  // Linux reports kilobytes
      AtomicOutputFile file(o->report);
      file.stream() << report.dump(2) << "\n";
      file.commit();
    }
    if (!o->preview.empty()) writeFitPreview(prepared, outcome.positions, o->preview);
    if (!o->writeTarget.empty()) writeMesh(prepared.targetMesh, o->writeTarget);
  });
}

}  // namespace sdm::cli
