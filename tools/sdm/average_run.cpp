#include "average_run.h"

#include <map>
#include <span>
#include <type_traits>

#include "core/errors.h"
#include "mesh/weld.h"
#include "number_range.h"
#include "option_ranges.h"
#include "pipeline/fit_job.h"

namespace sdm::cli {
namespace {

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

// Vertices at one position in every fit (the copies a glTF template splits at its UV seams,
// which a fit moves together) are one point of the shape. The welding of the first fit, or none
// when some fit moves copies apart.
Welding seamCopies(const std::vector<std::vector<glm::vec3>>& fits) {
  Welding welding = weldByPosition(fits.front());
  for (const std::vector<glm::vec3>& fit : fits)
    for (std::size_t v = 0; v < fit.size(); ++v)
      if (fit[v] != fit[welding.firstFileVertex[welding.toWelded[v]]]) {
        welding.toWelded.resize(fit.size());
        welding.firstFileVertex.resize(fit.size());
        for (std::uint32_t u = 0; u < fit.size(); ++u) welding.toWelded[u] = welding.firstFileVertex[u] = u;
        return welding;
      }
  return welding;
}

// The average of one copy of each point, so that a seam does not weigh its points more in the
// alignment and the modes, written back to every copy.
ShapeAverage averageOfPoints(const std::vector<std::vector<glm::vec3>>& fits, const Welding& welding,
                             const ShapeAverageOptions& options) {
  std::vector<std::vector<glm::vec3>> points(fits.size(), std::vector<glm::vec3>(welding.weldedCount()));
  for (std::size_t i = 0; i < fits.size(); ++i)
    for (std::size_t w = 0; w < welding.weldedCount(); ++w) points[i][w] = fits[i][welding.firstFileVertex[w]];
  const std::vector<std::span<const glm::vec3>> shapes(points.begin(), points.end());
  ShapeAverage average = averageShapes(shapes, options);
  auto toFile = [&](auto& perPoint) {
    std::remove_reference_t<decltype(perPoint)> perVertex(welding.toWelded.size());
    for (std::size_t v = 0; v < perVertex.size(); ++v) perVertex[v] = perPoint[welding.toWelded[v]];
    perPoint = std::move(perVertex);
  };
  toFile(average.mean);
  for (ShapeMode& mode : average.modes.modes) toFile(mode.direction);
  return average;
}

}  // namespace

void addAverageOptions(CLI::App* command, std::string& align, std::size_t& modes) {
  command->add_option("--align", align, "Procrustes alignment before averaging: none, rigid or similarity")
      ->check(CLI::IsMember({"none", "rigid", "similarity"}))
      ->capture_default_str();
  command->add_option("--modes", modes, "Principal modes written as morph targets, at most inputs - 1")
      ->check(within(ranges::kModes));
}

void checkFitsOrManifest(bool fitsGiven, bool manifestGiven) {
  if (fitsGiven == manifestGiven)
    throw InputError(fitsGiven ? "sdm average: give the fits or --manifest, not both"
                               : "sdm average: no fits given (FIT... or --manifest SUMMARY.json)");
}

void checkModeCount(std::size_t modes, std::size_t fits) {
  if (modes > fits - 1)
    throw InputError("--modes: " + std::to_string(modes) + " asked for, but " + std::to_string(fits) +
                     (fits == 1 ? " fit has" : " fits have") + " at most " + std::to_string(fits - 1) +
                     " (inputs - 1)");
}

AverageRun averageFits(AverageInputs fits, const std::string& align, std::size_t modes) {
  AverageRun run;
  const Welding welding = seamCopies(fits.positions);
  run.points = welding.weldedCount();
  run.average = averageOfPoints(fits.positions, welding, {kAlignments.at(align), modes});
  fits.positions.clear();
  run.mean = meanMesh(std::move(fits.first), run.average);
  return run;
}

nlohmann::json averageReport(const nlohmann::json& output, const std::string& align,
                             const std::vector<std::string>& files, const AverageRun& run, bool modesWritten) {
  const ShapeAverage& average = run.average;
  const Mesh& mesh = run.mean;
  nlohmann::json inputs = nlohmann::json::array();
  for (std::size_t i = 0; i < files.size(); ++i)
    inputs.push_back({{"file", files[i]},
                      {"transform", transformJson(average.transforms[i])},
                      {"coefficients", average.modes.coefficients[i]}});
  nlohmann::json modes = modesJson(average.modes);
  for (std::size_t k = 0; k < modes.size(); ++k) modes[k]["name"] = modeName(k);
  return {{"output", output},
          {"vertices", mesh.vertexCount()},
          {"points", run.points},
          {"faces", mesh.faceCount()},
          {"alignment",
           {{"kind", align},
            {"iterations", average.alignmentIterations},
            {"last_change", average.alignmentChange}}},
          {"total_variance", average.modes.totalVariance},
          {"modes", modes},
          {"modes_written", modesWritten},
          {"inputs", inputs}};
}

}  // namespace sdm::cli
