// sdm average FIT... -o MEAN.glb: the vertex-by-vertex mean of fits of one template, after an
// optional Procrustes alignment, with the first principal modes as glTF morph targets
// (docs/average.md).
#include <sys/resource.h>

#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "average_inputs.h"
#include "commands.h"
#include "core/errors.h"
#include "core/stopwatch.h"
#include "io/atomic_file.h"
#include "io/attribute_loss.h"
#include "io/input/read_error.h"
#include "io/mesh_io.h"
#include "mesh/weld.h"
#include "option_ranges.h"
#include "output_checks.h"
#include "pipeline/fit_job.h"
#include "shape/shape_average.h"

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

const std::map<std::string, Alignment> kAlignments{
    {"none", Alignment::None}, {"rigid", Alignment::Rigid}, {"similarity", Alignment::Similarity}};

std::string modeName(std::size_t k) {
  return "mode_" + std::to_string(k + 1);
}

nlohmann::json transformJson(const SimilarityTransform& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (int row = 0; row < 3; ++row)
    rows.push_back({t.rotation[0][row], t.rotation[1][row], t.rotation[2][row]});
  return {{"rotation", rows},
          {"scale", t.scale},
          {"translation", {t.translation.x, t.translation.y, t.translation.z}}};
}

nlohmann::json modesJson(const ShapeModes& modes) {
  nlohmann::json list = nlohmann::json::array();
  for (const ShapeMode& mode : modes.modes)
    list.push_back({{"variance_share", mode.varianceShare}, {"std_dev", mode.stdDev()}});
  return list;
}

// The first fit's content (UVs, colours, the template's own scalars) on the mean's positions,
// with normals of the mean and the modes as morph targets scaled to one standard deviation.
// The source document is dropped: its node transforms, skins and morph targets belong to the
// template's shape, not the mean's, so the mean is written as a plain glTF asset.
Mesh meanMesh(Mesh first, const ShapeAverage& average) {
  Mesh mesh = std::move(first);
  mesh.source.reset();
  mesh.positions = average.mean;
  std::erase_if(mesh.scalars,
                [](const ScalarAttribute& s) { return s.name == "_ERROR" || s.name == "_SUPPORT"; });
  const WeldedMesh welded = weld(mesh);
  mesh.normals = recomputeNormals(welded.welding, welded.positions, welded.triangles);
  for (std::size_t k = 0; k < average.modes.modes.size(); ++k) {
    const ShapeMode& mode = average.modes.modes[k];
    MorphTarget target{modeName(k), std::vector<glm::vec3>(mode.direction.size())};
    for (std::size_t v = 0; v < mode.direction.size(); ++v)
      target.positionDisplacements[v] = glm::vec3(mode.direction[v] * mode.stdDev());
    mesh.morphTargets.push_back(std::move(target));
  }
  if (!mesh.morphTargets.empty()) {
    const nlohmann::json extras = {{"sdm_modes", modesJson(average.modes)}};
    mesh.extrasJson = extras.dump();
  }
  return mesh;
}

nlohmann::json reportJson(const AverageOptions& o, const std::vector<std::string>& files,
                          const ShapeAverage& average, const Mesh& mesh, bool modesWritten) {
  nlohmann::json inputs = nlohmann::json::array();
  for (std::size_t i = 0; i < files.size(); ++i)
    inputs.push_back({{"file", files[i]},
                      {"transform", transformJson(average.transforms[i])},
                      {"coefficients", average.modes.coefficients[i]}});
  nlohmann::json modes = modesJson(average.modes);
  for (std::size_t k = 0; k < modes.size(); ++k) modes[k]["name"] = modeName(k);
  return {{"output", o.output},
          {"vertices", mesh.vertexCount()},
          {"faces", mesh.faceCount()},
          {"alignment",
           {{"kind", o.align},
            {"iterations", average.alignmentIterations},
            {"last_change", average.alignmentChange}}},
          {"total_variance", average.modes.totalVariance},
          {"modes", modes},
          {"modes_written", modesWritten},
          {"inputs", inputs}};
}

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
  command->add_option("--align", o->align, "Procrustes alignment before averaging: none, rigid or similarity")
      ->check(CLI::IsMember({"none", "rigid", "similarity"}))
      ->capture_default_str();
  command->add_option("--modes", o->modes, "Principal modes written as morph targets, at most inputs - 1")
      ->check(within(ranges::kModes));
  command->add_option("--report", o->report,
                      "Write a JSON report: modes, per-input coefficients and alignment");
  command->callback([o] {
    const auto start = Clock::now();
    if (o->fits.empty() == o->manifest.empty())
      throw InputError(o->fits.empty() ? "sdm average: no fits given (FIT... or --manifest SUMMARY.json)"
                                       : "sdm average: give the fits or --manifest, not both");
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
    if (o->modes > files.size() - 1)
      throw InputError("--modes: " + std::to_string(o->modes) + " asked for, but " +
                       std::to_string(files.size()) + (files.size() == 1 ? " fit has" : " fits have") +
                       " at most " + std::to_string(files.size() - 1) + " (inputs - 1)");

    AverageInputs fits = readFits(files);
    std::vector<std::span<const glm::vec3>> shapes(fits.positions.begin(), fits.positions.end());
    const ShapeAverage average = averageShapes(shapes, {kAlignments.at(o->align), o->modes});
    fits.positions.clear();
    const Mesh mesh = meanMesh(std::move(fits.first), average);
    const MeshFormat format = formatFromPath(o->output);
    writeMesh(mesh, o->output);
    const std::string leftOut = attributesLeftOutLine(mesh, displayPath(o->output), format);
    if (!leftOut.empty()) std::cerr << "sdm average: " << leftOut << "\n";
    const bool modesWritten = format == MeshFormat::Glb || format == MeshFormat::Gltf;
    if (!o->report.empty()) {
      nlohmann::json report = reportJson(*o, files, average, mesh, modesWritten);
      report["wall_seconds"] = secondsSince(start);
      rusage usage{};
      getrusage(RUSAGE_SELF, &usage);
      report["peak_memory_mb"] = double(usage.ru_maxrss) / 1024.0;  // Linux reports kilobytes
      AtomicOutputFile file(o->report);
      file.stream() << report.dump(2) << "\n";
      file.commit();
    }
    std::cerr << "sdm average: wrote " << o->output << " (mean of " << files.size() << " fits, "
              << mesh.vertexCount() << " vertices, " << average.modes.modes.size() << " modes)\n";
  });
}

}  // namespace sdm::cli
