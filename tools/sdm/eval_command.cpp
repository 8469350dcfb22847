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
#include "pipeline/eval_job.h"

namespace sdm::cli {
namespace {

struct EvalOptions {
  std::string mesh;
  std::string target;
  std::string source;
  bool json = false;
  bool listDefects = false;
  QualityOptions quality;
};

WeldedMesh readMeasuredMesh(const std::string& path) { return measuredMesh(readMesh(path), path); }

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
                      number(100.0 * options.quality.coverageFraction) + "% of the diagonal)");
  if (r.measuredAgainstData) row("without data", std::to_string(r.verticesWithoutData) + " vertices over no data");
  row("error D (eq. 3)", number(r.errorD));
  if (r.distortion) {
    const Distortion& d = *r.distortion;
    row("angle error", "mean " + number(d.meanAngleError) + " deg, max " + number(d.maxAngleError) + " deg");
    row("area log ratio", "mean " + number(d.meanAreaLog) + ", max " + number(d.maxAreaLog));
    row("conformal ratio", "mean " + number(d.meanConformal) + ", max " + number(d.maxConformal));
  }
  row("samples", std::to_string(options.quality.samples) + " per surface plus vertices, seed " +
                     std::to_string(options.quality.seed));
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
  command->add_option("--samples", o->quality.samples, "Random points on each surface, besides the vertices")
      ->capture_default_str()
      ->check(within(ranges::kSamples));
  command->add_option("--seed", o->quality.seed, "Seed of the random samples")
      ->capture_default_str()
      ->check(within(ranges::kSeed));
  command->add_option("--coverage", o->quality.coverageFraction, "Covered means within this fraction of the target's diagonal")
      ->capture_default_str()
      ->check(within(ranges::kCoverage));
  command->callback([o] {
    const WeldedMesh mesh = readMeasuredMesh(o->mesh);
    const std::vector<glm::vec3> source =
        o->source.empty() ? std::vector<glm::vec3>{} : sourcePositions(readMesh(o->source), o->source, mesh, o->mesh);
    const MeasuredTarget target = measuredTarget(o->target);
    const std::optional<DataReference> data = target.dataReference();
    const QualityReport report = evaluateQuality(mesh.positions, mesh.triangles, target.measured(), o->quality, source,
                                                 data ? &*data : nullptr);
    if (o->json) std::cout << evalJson(report, o->listDefects).dump(2) << "\n";
    else printText(report, *o, mesh, target);
  });
}

}  // namespace sdm::cli
