#include "pipeline/eval_job.h"

#include <filesystem>

#include "core/errors.h"
#include "mesh/mesh_report.h"
#include "primitives/primitives.h"

namespace sdm {

WeldedMesh measuredMesh(const Mesh& mesh, const std::string& label) {
  const MeshReport report = inspectMesh(mesh);
  if (report.faces == 0) throw InputError(label + ": no faces (the mesh has " + std::to_string(report.vertices) + " vertices)");
  if (report.nonFiniteCoordinates > 0) throw InputError(firstProblemLine(report, label));  // checked first, so listed first
  return weld(mesh);
}

namespace {

MeasuredTarget described(LoadedTarget loaded, const std::string& label) {
  MeasuredTarget target;
  target.file = std::move(loaded);
  const PreparedTarget& p = target.file->preparation;
  target.description = label;
  if (target.file->data)
    target.description += std::string(" (") + (p.isPointCloud() ? "point cloud, " : "") + "measured against its data; proxy " +
                          proxySourceName(p.source) + (p.simplified ? ", simplified" : "") + ")";
  return target;
}

}  // namespace

MeasuredTarget measuredTarget(const std::string& input) {
  if (looksLikePrimitiveSpec(input) && !std::filesystem::exists(input)) {
    MeasuredTarget target;
    const PrimitiveSpec spec = parsePrimitiveSpec(input);
    const WeldedMesh mesh = weld(makePrimitive(spec));
    std::unique_ptr<AnalyticSurface> exact = makeAnalyticSurface(spec);
    target.description = input + (exact ? " (exact surface)" : " (tessellated)");
    target.surface = std::make_unique<TargetSurface>(mesh.positions, mesh.triangles, std::move(exact));
    return target;
  }
  return described(loadTarget(input), input);
}

MeasuredTarget measuredTarget(Mesh mesh, const std::string& label) {
  return described(loadTarget(std::move(mesh), label, 0, 1), label);
}

std::vector<glm::vec3> sourcePositions(const Mesh& sourceMesh, const std::string& label, const WeldedMesh& measured,
                                       const std::string& measuredLabel) {
  const WeldedMesh source = weld(sourceMesh);
  const std::string prefix = label + ": not the same mesh as " + measuredLabel;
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

nlohmann::json evalJson(const QualityReport& report, bool listDefects) {
  nlohmann::json j = report.toJson();
  if (listDefects) j["flipped_face_list"] = report.flippedFaceList, j["self_intersecting_pair_list"] = report.selfIntersectingPairList;
  return j;
}

}  // namespace sdm
