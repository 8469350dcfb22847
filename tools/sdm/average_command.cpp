// sdm average FIT... -o MEAN.glb: the vertex-by-vertex mean of fits of one template, after an
// optional Procrustes alignment, with the first principal modes as glTF morph targets
// (docs/average.md).

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "average_inputs.h"
#include "average_run.h"
#include "commands.h"
#include "core/peak_memory.h"
#include "core/errors.h"
#include "core/stopwatch.h"
#include "io/atomic_file.h"
#include "io/attribute_loss.h"
#include "io/input/read_error.h"
#include "io/mesh_io.h"
#include "output_checks.h"

namespace sdm::cli {
namespace {

struct AverageOptions {
  std::vector<std::string> fits;
  std::string manifest;
  std::string output;
  std::string report;
  std::string align = "none";
  std::size_t modes = 0;
};

}  // namespace

void addAverageCommand(CLI::App& app) {
  auto o = std::make_shared<AverageOptions>();
  CLI::App* command = app.add_subcommand("average",
                                         "Average fits of one template vertex by vertex, optionally after "
                                         "Procrustes alignment, with principal modes as morph targets; "
                                         "see docs/average.md");
  command->add_option("FIT", o->fits, "Fitted meshes of one template (same vertices, same faces)");
  command->add_option("--manifest", o->manifest,
                      "A batch summary (JSON with \"items\"): average its items with status \"ok\"");
  command
      ->add_option("-o,--output", o->output,
                   "The mean (.glb/.gltf carry the modes; .obj/.ply/.off the mean only)")
      ->required();
  addAverageOptions(command, o->align, o->modes);
  command->add_option("--report", o->report,
                      "Write a JSON report: modes, per-input coefficients and alignment");
  command->callback([o] {
    const auto start = Clock::now();
    checkFitsOrManifest(!o->fits.empty(), !o->manifest.empty());
    requireWritableMeshFormat(o->output);
    std::vector<std::string> files = o->fits;
    std::vector<NamedFile> inputs{{"--manifest", o->manifest}};
    if (!o->manifest.empty()) {
      const ManifestFits listed = readManifest(o->manifest);
      files = listed.files;
      if (listed.leftOut > 0)
        std::cerr << "sdm average: " << o->manifest << ": " << listed.leftOut << " of "
                  << listed.leftOut + files.size() << " items left out (status not \"ok\")\n";
    }
    for (const std::string& file : files) inputs.push_back({"FIT", file});
    checkOutputs({{"-o", o->output}, {"--report", o->report}}, inputs);
    checkModeCount(o->modes, files.size());

    const AverageRun run = averageFits(readFits(files), o->align, o->modes);
    const Mesh& mesh = run.mean;
    const MeshFormat format = formatFromPath(o->output);
    writeMesh(mesh, o->output);
    const std::string leftOut = attributesLeftOutLine(mesh, displayPath(o->output), format);
    if (!leftOut.empty()) std::cerr << "sdm average: " << leftOut << "\n";
    const bool modesWritten = format == MeshFormat::Glb || format == MeshFormat::Gltf;
    if (!o->report.empty()) {
      nlohmann::json report = averageReport(o->output, o->align, files, run, modesWritten);
      report["wall_seconds"] = secondsSince(start);
      report["peak_memory_mb"] = peakMemoryMegabytes();
      AtomicOutputFile file(o->report);
      file.stream() << report.dump(2) << "\n";
      file.commit();
    }
    std::cerr << "sdm average: wrote " << o->output << " (mean of " << files.size() << " fits, "
              << mesh.vertexCount() << " vertices, " << run.average.modes.modes.size() << " modes)\n";
  });
}

}  // namespace sdm::cli
