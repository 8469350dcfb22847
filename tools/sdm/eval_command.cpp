// sdm eval MESH --target T [--source S]: how well MESH fits T, and whether it is a clean surface.
// It reports and does not judge: exit 0 whatever the figures, 2 when the input cannot be used.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "core/errors.h"
#include "eval/quality.h"
#include "io/mesh_io.h"
#include "mesh/mesh_report.h"
#include "mesh/weld.h"
#include "option_ranges.h"
#include "pipeline/fit_job.h"
#include "primitives/primitives.h"

namespace sdm::cli {
namespace {

struct EvalOptions {
  std::string mesh;
  std::string target;
  std::string source;
  bool json = false;
  bool listDefects = false;
  std::size_t samples = 100000;
  std::uint64_t seed = 1;
  double coverageFraction = 0.01;
};

struct MeasuredTarget {
  std::unique_ptr<TargetSurface> surface;  // the target (a primitive)
  std::optional<LoadedTarget> file;        // or a file, prepared
  std::string description;  // for the text table
  const TargetSurface& measured() const { return file ? *file->proxy : *surface; }
};

// The mesh being measured: any readable mesh with faces and finite coordinates. Its topology is
// reported, not required (an open or self-intersecting result is what eval is there to show).
WeldedMesh readMeasuredMesh(const std::string& path) {
  const Mesh mesh = readMesh(path);
  const MeshReport report = inspectMesh(mesh);
  if (report.faces == 0) throw InputError(path + ": no faces (the mesh has " + std::to_string(report.vertices) + " vertices)");
  if (report.nonFiniteCoordinates > 0) throw InputError(firstProblemLine(report, path));  // checked first, so listed first
  return weld(mesh);
}

// A primitive spec (unless a file of that name exists), or a file of any kind, prepared as
// `sdm fit` prepares it (target_preparation.h).
MeasuredTarget measuredTarget(const std::string& input) {
  MeasuredTarget target;
  if (looksLikePrimitiveSpec(input) && !std::filesystem::exists(input)) {
    const PrimitiveSpec spec = parsePrimitiveSpec(input);
    const WeldedMesh mesh = weld(makePrimitive(spec));
    std::unique_ptr<AnalyticSurface> exact = makeAnalyticSurface(spec);
    target.description = input + (exact ? " (exact surface)" : " (tessellated)");
    target.surface = std::make_unique<TargetSurface>(mesh.positions, mesh.triangles, std::move(exact));
    return target;
  }
  target.file = loadTarget(input);
  const PreparedTarget& p = target.file->preparation;
  target.description = input;
  if (target.file->data)
    target.description += std::string(" (") + (p.isPointCloud() ? "point cloud, " : "") + "measured against its data; proxy " +
                          proxySourceName(p.source) + (p.simplified ? ", simplified" : "") + ")";
  return target;
}

// The source must be the same mesh as MESH in another pose: same welded vertices, same faces.
std::vector<glm::vec3> readSource(const std::string& path, const WeldedMesh& measured, const std::string& measuredPath) {
  const WeldedMesh source = weld(readMesh(path));
  const std::string prefix = path + ": not the same mesh as " + measuredPath;
  if (source.positions.size() != measured.positions.size())
    throw InputError(prefix + " (" + std::to_string(source.positions.size()) + " vs " +
                     std::to_string(measured.positions.size()) + " vertices)");
  if (source.triangles.size() != measured.triangles.size())
    throw InputError(prefix + " (" + std::to_string(source.triangles.size()) + " vs " +
                     std::to_string(measured.triangles.size()) + " faces)");
  for (std::size_t f = 0; f < source.triangles.size(); ++f)
    if (source.triangles[f] != measured.triangles[f])
      throw InputError(prefix + " (face " + std::to_string(f) + " has other vertices)");
  return source.positions;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string percentOf(double value, double whole) { return whole > 0.0 ? number(100.0 * value / whole) + "%" : "-"; }

void printText(const QualityReport& r, const EvalOptions& options, const WeldedMesh& mesh, const MeasuredTarget& target) {
  auto row = [](const char* key, const std::string& value) { std::printf("%-20s %s\n", key, value.c_str()); };
  row("mesh", options.mesh + " (" + std::to_string(mesh.positions.size()) + " vertices, " + std::to_string(r.faces) + " faces)");
  row("target", target.description + ", diagonal " + number(r.targetDiagonal));
  row("flipped faces", std::to_string(r.flippedFaces) + " of " + std::to_string(r.faces));
  row("degenerate faces", std::to_string(r.degenerateFaces));
  row("self-intersections", std::to_string(r.selfIntersectingPairs) + " face pairs");
  std::printf("%-20s %-27s %-27s %s\n", "distance", "max", "p95", "mean");
  auto distances = [&r](const char* name, const DistanceStats& d) {
    auto cell = [&r](double value) { return number(value) + " (" + percentOf(value, r.targetDiagonal) + ")"; };
    std::printf("  %-18s %-27s %-27s %s\n", name, cell(d.max).c_str(), cell(d.p95).c_str(), cell(d.mean).c_str());
  };
  distances("mesh -> target", r.outputToTarget);
  distances("target -> mesh", r.targetToOutput);
  row("coverage", number(100.0 * r.coverage) + "% of target samples within " + number(r.coverageDistance) + " (" +
                      number(100.0 * options.coverageFraction) + "% of the diagonal)");
  if (r.measuredAgainstData) row("without data", std::to_string(r.verticesWithoutData) + " vertices over no data");
  row("error D (eq. 3)", number(r.errorD));
  if (r.distortion) {
    const Distortion& d = *r.distortion;
    row("angle error", "mean " + number(d.meanAngleError) + " deg, max " + number(d.maxAngleError) + " deg");
    row("area log ratio", "mean " + number(d.meanAreaLog) + ", max " + number(d.maxAreaLog));
    row("conformal ratio", "mean " + number(d.meanConformal) + ", max " + number(d.maxConformal));
  }
  row("samples", std::to_string(options.samples) + " per surface plus vertices, seed " + std::to_string(options.seed));
  if (options.listDefects) {
    std::string flipped, crossing;
    for (std::uint32_t f : r.flippedFaceList) flipped += " " + std::to_string(f);
    for (const auto& [f, g] : r.selfIntersectingPairList) crossing += " " + std::to_string(f) + "/" + std::to_string(g);
    row("flipped face list", flipped.empty() ? " -" : flipped.substr(1));
    row("crossing pair list", crossing.empty() ? " -" : crossing.substr(1));
  }
}

}  // namespace

void addEvalCommand(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* command = app.add_subcommand("eval", "Measure how well a mesh fits a target (distances, coverage, flips, "
                                                 "self-intersections, distortion); see docs/metrics.md");
  command->add_option("MESH", o->mesh, "The mesh to measure (e.g. a fit's output)")->required();
  command->add_option("-t,--target", o->target, "Target: a mesh file (open, holed or dirty ones too), a point cloud, "
                                                "or a primitive spec (sphere:L5)")->required();
  command->add_option("-s,--source", o->source, "The same mesh before the fit, for the distortion figures");
  command->add_flag("--json", o->json, "Print the report as JSON");
  command->add_flag("--list-defects", o->listDefects,
                    "Also list the flipped faces and the crossing face pairs (face indices in the file's order)");
  command->add_option("--samples", o->samples, "Random points on each surface, besides the vertices")
      ->check(within(ranges::kSamples));
  command->add_option("--seed", o->seed, "Seed of the random samples")->check(within(ranges::kSeed));
  command->add_option("--coverage", o->coverageFraction, "Covered means within this fraction of the target's diagonal (default 0.01)")
      ->check(within(ranges::kCoverage));
  command->callback([o] {
    const WeldedMesh mesh = readMeasuredMesh(o->mesh);
    const std::vector<glm::vec3> source = o->source.empty() ? std::vector<glm::vec3>{} : readSource(o->source, mesh, o->mesh);
    const MeasuredTarget target = measuredTarget(o->target);
    QualityOptions options;
    options.samples = o->samples;
    options.seed = o->seed;
    options.coverageFraction = o->coverageFraction;
    const std::optional<DataReference> data = target.file ? target.file->dataReference() : std::nullopt;
    const QualityReport report = evaluateQuality(mesh.positions, mesh.triangles, target.measured(), options, source,
                                                 data ? &*data : nullptr);
    if (o->json) {
      nlohmann::json j = report.toJson();
      if (o->listDefects) j["flipped_face_list"] = report.flippedFaceList, j["self_intersecting_pair_list"] = report.selfIntersectingPairList;
      std::cout << j.dump(2) << "\n";
    }
    else printText(report, *o, mesh, target);
  });
}

}  // namespace sdm::cli
