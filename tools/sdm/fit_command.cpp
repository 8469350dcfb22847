// sdm fit TEMPLATE TARGET -o OUT: fit a template mesh onto a target surface.
#include <tbb/global_control.h>

#include <cstdio>

#include "commands.h"
#include "fit_flags.h"
#include "fit_preview.h"
#include "output_checks.h"
#include "progress_sinks.h"
#include "core/stopwatch.h"
#include "io/atomic_file.h"
#include "io/attribute_loss.h"
#include "io/input/read_error.h"
#include "io/mesh_io.h"
#include "pipeline/fit_run.h"
#include "vulkan/backend_factory.h"

namespace sdm::cli {
namespace {

struct FitCommandOptions {
  FitFlags flags;
  FitRequest request;
  std::string output, report, preview, writeTarget;
};

}  // namespace

void addFitCommand(CLI::App& app) {
  auto o = std::make_shared<FitCommandOptions>();
  CLI::App* command = app.add_subcommand("fit", "Fit TEMPLATE onto TARGET keeping the template's connectivity");
  command->add_option("TEMPLATE", o->request.templateInput, "Template mesh file or primitive (sphere, sphere:L5, humanoid, ...)")->required();
  command->add_option("TARGET", o->request.targetInput, "Target: a mesh file (closed, open, holed or dirty), a point cloud (with or without normals) or a primitive")->required();
  command->add_option("-o,--output", o->output, "Fitted mesh (the template's content with new positions)")->required();
  command->add_option("--report", o->report, "Write a JSON report: inputs, parameters, times, quality");
  command->add_option("--features", o->request.featuresFile, "Feature constraints (JSON: template vertex -> target vertex or point)");
  addFitFlags(command, o->flags, "Progress on stderr: auto (a line on a terminal, else nothing), json (JSON lines) or none");
  command->add_option("--write-target", o->writeTarget,
                      "Also write the surface the fit ran on: a primitive target as tessellated and placed, or a file "
                      "target's closed proxy");
  command->add_option("--preview", o->preview, "Write a PNG: the template as placed | the fit | the fit coloured by error");
  command->callback([o] {
    FitRequest& request = o->request;
    requireWritableMeshFormat(o->output);
    if (!o->preview.empty()) checkPreviewPath(o->preview);
    if (!o->writeTarget.empty()) requireWritableMeshFormat(o->writeTarget);
    checkOutputs({{"-o", o->output}, {"--report", o->report}, {"--preview", o->preview}, {"--write-target", o->writeTarget}},
                 {{"TEMPLATE", request.templateInput}, {"TARGET", request.targetInput}, {"--features", request.featuresFile}});
    const std::unique_ptr<ProgressSink> progress = makeProgressSink(o->flags.progress);
    applyFitFlags(o->flags, request);

    const int threads = fitThreads(o->flags);
    tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    std::string backendDescription;
    const std::unique_ptr<FitBackend> backend = makeBackend(o->flags.backend, o->flags.device, threads, backendDescription);
    const auto started = Clock::now();
    const PreparedFit prepared = prepareFit(request);
    // The counts the options derive from the mesh sizes (selections a pass) are bounded now,
    // before anything is allocated for them; runFit resolves them again.
    resolveParameters(request.options, prepared.problem.start.size(), prepared.target->controlPoints().size());
    // Said only once the inputs passed their checks: a refusal stays one line.
    std::fprintf(stderr, "sdm fit: backend %s\n", backendDescription.c_str());
    const CompletedFit fit = completeFit(prepared, request.options, *backend, *progress);
    writeMesh(fit.mesh, o->output);
    const std::string leftOut = attributesLeftOutLine(fit.mesh, displayPath(o->output), formatFromPath(o->output));
    if (!leftOut.empty()) std::fprintf(stderr, "sdm fit: %s\n", leftOut.c_str());
    FitTimes times;
    times.fitSeconds = secondsSince(started);
    const auto measuring = Clock::now();
    const QualityReport quality = measureFit(prepared, fit, request.options.seed);
    times.qualitySeconds = secondsSince(measuring);
    std::fprintf(stderr, "sdm fit: %s\n", fitResultLine(o->output, fit, quality, times.fitSeconds).c_str());
    const nlohmann::json& finish = fit.outcome.report.contains("finish") ? fit.outcome.report["finish"] : nlohmann::json();
    if (finish.contains("not_fold_free")) std::fprintf(stderr, "sdm fit: %s\n", finish["not_fold_free"].get<std::string>().c_str());
    if (!o->report.empty()) {
      AtomicOutputFile file(o->report);
      file.stream() << fitReport(prepared, fit, quality, times, o->output, backendDescription).dump(2) << "\n";
      file.commit();
    }
    if (!o->preview.empty()) writeFitPreview(prepared, fit.outcome.positions, o->preview);
    if (!o->writeTarget.empty()) writeMesh(prepared.targetMesh, o->writeTarget);
  });
}

}  // namespace sdm::cli
