#include "pipeline/fit_job.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "core/errors.h"
#include "fit/data_snap.h"
#include "fit/feature_file.h"
#include "geometry/self_intersection.h"
#include "geometry/triangle_geometry.h"
#include "geometry/triangle_scene.h"
#include "io/mesh_io.h"
#include "io/obj_document.h"
#include "mesh/mesh_report.h"
#include "primitives/primitives.h"
#include "surface/data_support.h"
#include "surface/face_orientation.h"

namespace sdm {
namespace {

bool isPrimitiveInput(const std::string& input) {
  return looksLikePrimitiveSpec(input) && !std::filesystem::exists(input);
}

// A primitive target tessellated finely enough to give every template vertex something to win:
// at least as many vertices as the template (10,242 at least), unless the user gave parameters.
Mesh tessellateTarget(const PrimitiveSpec& spec, const PlacedPrimitive& placed, std::size_t minVertices, bool userSized) {
  PlacedPrimitive p = placed;
  if (!userSized) {
    for (int step = 0; step < 12; ++step) {
      const Mesh trial = makePrimitive(p.spec);
      if (trial.vertexCount() >= minVertices) break;
      if (spec.kind == "sphere" || spec.kind == "ellipsoid") {
        if (p.spec.level >= 8) break;
        ++p.spec.level;
      } else if (spec.kind == "cylinder" || spec.kind == "capsule") {
        p.spec.segments = int(p.spec.segments * 1.5);
      } else {
        p.spec.resolution = int(p.spec.resolution * 1.3);
      }
    }
  }
  return placedPrimitiveMesh(p);
}

nlohmann::json similarityJson(const Similarity& s) {
  nlohmann::json rotation = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rotation.push_back({s.rotation[0][r], s.rotation[1][r], s.rotation[2][r]});
  return {{"scale", s.scale}, {"translation", {s.translation.x, s.translation.y, s.translation.z}}, {"rotation", rotation}};
}

nlohmann::json specJson(const PrimitiveSpec& s) {
  return {{"kind", s.kind},
          {"level", s.level},
          {"radius", s.radius},
          {"radii", {s.radii.x, s.radii.y, s.radii.z}},
          {"height", s.height},
          {"size", {s.size.x, s.size.y, s.size.z}},
          {"segments", s.segments},
          {"resolution", s.resolution},
          {"center", {s.center.x, s.center.y, s.center.z}}};
}

}  // namespace

std::optional<Similarity> workingFrame(std::span<const glm::vec3> points) {
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
  for (const glm::vec3& p : points)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
  if (!(lo.x <= hi.x)) return std::nullopt;  // no finite point: refused elsewhere
  const double extent = glm::length(hi - lo);
  const double offset = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
  if (extent >= kMinWorkingExtent && extent <= kMaxWorkingExtent && offset <= kMaxWorkingExtent) return std::nullopt;
  if (!(extent > 0.0)) return std::nullopt;  // a single point: refused elsewhere
  Similarity frame;
  frame.scale = float(1.0 / extent);
  frame.translation = glm::vec3(-0.5 * (lo + hi) / extent);
  return frame;
}

namespace {

glm::vec3 backToFile(const Similarity& frame, const glm::vec3& p) { return (p - frame.translation) / frame.scale; }

}  // namespace

LoadedTarget loadTarget(const std::string& path, std::size_t controlPoints, std::uint64_t seed) {
  return loadTarget(readMesh(path), path, controlPoints, seed);
}

LoadedTarget loadTarget(Mesh file, const std::string& label, std::size_t controlPoints, std::uint64_t seed) {
  LoadedTarget target;
  target.file = std::move(file);
  target.preparation = prepareTarget(target.file, label);
  const PreparedTarget& p = target.preparation;
  target.proxy = std::make_unique<TargetSurface>(p.proxy.positions, p.proxy.triangles, nullptr, controlPoints, seed);
  if (p.source != ProxySource::Input || p.simplified) {
    if (p.isPointCloud()) target.data = std::make_unique<TargetSurface>(p.dataPoints, p.dataNormals, p.dataSpacing);
    else target.data = std::make_unique<TargetSurface>(TargetSurface::Open{}, p.dataPoints, p.dataTriangles);
  }
  return target;
}

std::optional<DataReference> LoadedTarget::dataReference() const {
  if (!data) return std::nullopt;
  return DataReference{*data, *proxy, preparation.proxyOnData, float(preparation.supportReach)};
}

std::optional<DataReference> PreparedFit::dataReference() const {
  if (!data) return std::nullopt;
  return DataReference{*data, *target, proxyOnData, supportReach};
}

std::vector<glm::vec3> recomputeNormals(const Welding& welding, std::span<const glm::vec3> welded,
                                        std::span<const glm::uvec3> weldedTriangles) {
  std::vector<glm::vec3> sum(welded.size(), glm::vec3(0.0f));
  for (const glm::uvec3& t : weldedTriangles) {
    const glm::vec3 n = triangleAreaVector(welded[t.x], welded[t.y], welded[t.z]);
    sum[t.x] += n, sum[t.y] += n, sum[t.z] += n;
  }
  std::vector<glm::vec3> normals(welding.toWelded.size());
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const glm::vec3 n = sum[welding.toWelded[i]];
    const float length = glm::length(n);
    normals[i] = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return normals;
}

namespace {

PreparedTemplate preparedTemplate(Mesh mesh, const std::string& input, nlohmann::json inputs) {
  PreparedTemplate out;
  out.input = input;
  out.mesh = std::move(mesh);
  out.inputs = std::move(inputs);
  out.inputs["vertices"] = out.mesh.vertexCount();
  out.inputs["faces"] = out.mesh.faceCount();
  out.welded = weld(out.mesh);
  return out;
}

}  // namespace

PreparedTemplate prepareTemplate(const std::string& input) {
  if (isPrimitiveInput(input)) {
    const PrimitiveSpec spec = parsePrimitiveSpec(input);
    PreparedTemplate out = preparedTemplate(makePrimitive(spec), input, {{"primitive", specJson(spec)}});
    out.isPrimitive = true;
    out.spec = spec;
    return out;
  }
  Mesh mesh = readMesh(input);
  requireFittable(mesh, input);
  return preparedTemplate(std::move(mesh), input, {{"file", input}});
}

PreparedTemplate prepareTemplate(Mesh mesh, const std::string& label) {
  requireFittable(mesh, label);
  return preparedTemplate(std::move(mesh), label, {{"mesh", label}});
}

void shareTemplateSphereMap(PreparedTemplate& prepared, double lambda) {
  SilentProgress silent;
  prepared.sphereMap = std::make_shared<const TemplateSphereMap>(
      templateSphereMap(prepared.welded.positions, prepared.welded.triangles, lambda, silent));
}

PreparedFit prepareFit(const FitRequest& request) { return prepareFit(prepareTemplate(request.templateInput), request); }

PreparedFit prepareFit(const PreparedTemplate& prepared, const FitRequest& request) {
  PreparedFit out;
  out.templateIsPrimitive = prepared.isPrimitive;
  out.templateMesh = prepared.mesh;
  out.welded = prepared.welded;
  out.inputs["template"] = prepared.inputs;

  // The target: a primitive, or a file of any kind, prepared (target_preparation.h). Both are
  // taken into a working frame first when the file's scale needs one (the target's, or the
  // template's when the target is a primitive placed inside it).
  out.targetIsPrimitive = !request.targetMesh && isPrimitiveInput(request.targetInput);
  const FitOptions& options = request.options;
  PrimitiveSpec targetSpec;
  std::optional<LoadedTarget> loaded;
  Mesh targetFile;
  if (out.targetIsPrimitive) targetSpec = parsePrimitiveSpec(request.targetInput);
  else targetFile = request.targetMesh ? *request.targetMesh : readMesh(request.targetInput);
  if (!out.targetIsPrimitive) out.frame = workingFrame(targetFile.positions);
  else if (!out.templateIsPrimitive) out.frame = workingFrame(out.welded.positions);
  if (out.frame) {
    for (glm::vec3& p : out.welded.positions) p = out.frame->apply(p);
    for (glm::vec3& p : targetFile.positions) p = out.frame->apply(p);
    out.inputs["working_frame"] = similarityJson(*out.frame);
  }
  if (!out.targetIsPrimitive) loaded = loadTarget(std::move(targetFile), request.targetInput, options.targetPoints, options.seed);

  // Features: check indices against the template now, before any work.
  std::vector<FeaturePair> features;
  if (!request.featuresFile.empty()) {
    features = readFeatureFile(request.featuresFile);
    // Indices are the file's: an OBJ split at its seams has more vertices than `v` lines.
    const std::size_t templateVertices = fileVertexCount(out.templateMesh);
    for (std::size_t i = 0; i < features.size(); ++i) {
      if (features[i].vertex >= templateVertices)
        throw InputError(request.featuresFile + ": feature " + std::to_string(i) + " names template vertex " +
                         std::to_string(features[i].vertex) + " but the template has " +
                         std::to_string(templateVertices) + " vertices");
      features[i].vertex = meshVertexOfFileVertex(out.templateMesh, features[i].vertex);
    }
  }

  // Build the target surface and place the two.
  std::vector<glm::vec3> start = out.welded.positions;
  std::vector<glm::vec3> targetVertices;  // per vertex of the target file or tessellation, for features
  const Mesh* targetAsRead = nullptr;     // the target file as read, when it is one
  if (out.targetIsPrimitive) {
    PlacedPrimitive placed{targetSpec, {}};
    placed.placement.translation = targetSpec.center;
    placed.spec.center = glm::vec3(0.0f);
    const bool place = request.placement == PlacementMode::Auto && !out.templateIsPrimitive;
    if (place) placed = placePrimitiveInside(targetSpec, out.welded.positions, out.welded.triangles, request.primitiveFraction);
    const bool userSized = request.targetInput.find(':') != std::string::npos;
    const std::size_t minVertices = std::clamp<std::size_t>(out.welded.positions.size(), 10242, 200000);
    out.targetMesh = tessellateTarget(targetSpec, placed, minVertices, userSized);
    const WeldedMesh weldedTarget = weld(out.targetMesh);
    out.target = std::make_unique<TargetSurface>(weldedTarget.positions, weldedTarget.triangles,
                                                 placedPrimitiveSurface(placed), options.targetPoints, options.seed);
    targetVertices = out.targetMesh.positions;
    out.inputs["target"] = {{"primitive", specJson(placed.spec)}, {"placement", similarityJson(placed.placement)},
                            {"placed_automatically", place}};
    out.inputs["target"]["vertices"] = out.targetMesh.vertexCount();
    out.inputs["target"]["faces"] = out.targetMesh.faceCount();
  } else {
    const PreparedTarget& preparation = loaded->preparation;
    out.target = std::move(loaded->proxy);
    out.data = std::move(loaded->data);
    out.snapReach = float(preparation.snapReach);
    out.proxyOnData = preparation.proxyOnData;
    out.supportReach = float(preparation.supportReach);
    out.targetMesh.positions = preparation.proxy.positions;
    out.targetMesh.triangles = preparation.proxy.triangles;
    targetVertices = loaded->file.positions;
    targetAsRead = &loaded->file;
    out.inputs["target"] = {{request.targetMesh ? "mesh" : "file", request.targetInput}, {"point_cloud", preparation.isPointCloud()},
                            {"preparation", preparation.toJson()}};
    out.inputs["target"]["vertices"] = loaded->file.vertexCount();
    out.inputs["target"]["faces"] = loaded->file.faceCount();
  }
  out.inputs["target"]["control_points"] = out.target->controlPoints().size();
  out.inputs["target"]["diagonal"] = out.target->diagonal();

  if (request.placement == PlacementMode::Auto && (out.templateIsPrimitive || !out.targetIsPrimitive)) {
    // The template encloses the target (the paper's assumption 2).
    const Similarity s = encloseTarget(out.welded.positions, out.welded.triangles, out.target->controlPoints().positions);
    for (glm::vec3& p : start) p = s.apply(p);
    out.inputs["template"]["placement"] = similarityJson(s);
  }
  out.inputs["placement"] = request.placement == PlacementMode::Auto ? "auto" : "none";

  out.problem.start = std::move(start);
  out.problem.rest = out.welded.positions;
  out.problem.triangles = out.welded.triangles;
  out.problem.target = out.target.get();
  out.problem.targetIsSphere = out.targetIsPrimitive && targetSpec.kind == "sphere";
  if (!out.frame) out.problem.templateMap = prepared.sphereMap;
  for (const FeaturePair& f : features) {
    glm::vec3 point = out.frame && !f.targetVertex ? out.frame->apply(f.point) : f.point;
    if (f.targetVertex) {
      const std::size_t fileVertices = targetAsRead ? fileVertexCount(*targetAsRead) : targetVertices.size();
      if (*f.targetVertex >= fileVertices)
        throw InputError(request.featuresFile + ": target vertex " + std::to_string(*f.targetVertex) +
                         " is out of range (the target has " + std::to_string(fileVertices) + " vertices)");
      point = targetVertices[targetAsRead ? meshVertexOfFileVertex(*targetAsRead, *f.targetVertex) : *f.targetVertex];
      if (!std::isfinite(point.x + point.y + point.z))
        throw InputError(request.featuresFile + ": target vertex " + std::to_string(*f.targetVertex) +
                         " has a non-finite position");
    }
    const TargetPoint onTarget = out.target->closest(point);
    out.problem.features.push_back({out.welded.welding.toWelded[f.vertex], onTarget.point, onTarget.normal});
  }
  if (out.frame)
    for (glm::vec3& p : out.targetMesh.positions) p = backToFile(*out.frame, p);
  return out;
}

nlohmann::json moveOntoData(const PreparedFit& prepared, std::vector<glm::vec3>& positions) {
  if (!prepared.data || !(prepared.snapReach > 0.0f)) return nullptr;
  std::vector<std::uint8_t> fixed(positions.size(), 0);
  for (const ResolvedFeature& f : prepared.problem.features) fixed[f.vertex] = 1;
  const std::optional<DataReference> reference = prepared.dataReference();
  const DataSupport support(*reference);
  const std::span<const glm::uvec3> triangles = prepared.problem.triangles;
  const BadFaces badFaces = [&](std::span<const glm::vec3> at) {
    const FaceOrientation orientation = classifyFaceOrientation(at, triangles, *prepared.target, &support);
    std::vector<std::uint8_t> bad(triangles.size(), 0);
    for (std::uint32_t f : orientation.flipped) bad[f] = 1;
    for (std::uint32_t f : orientation.degenerate) bad[f] = 1;
    for (const FacePair& pair : findSelfIntersections(TriangleScene(at, triangles))) bad[pair.first] = bad[pair.second] = 1;
    std::vector<std::uint32_t> list;
    for (std::uint32_t f = 0; f < triangles.size(); ++f)
      if (bad[f]) list.push_back(f);
    return list;
  };
  const SnapResult snap = snapOntoData(positions, triangles, *prepared.target, *prepared.data, prepared.snapReach, fixed, badFaces);
  return {{"reach", prepared.snapReach}, {"moved", snap.moved}, {"moved_back", snap.reverted}, {"rounds", snap.rounds},
          {"undone", snap.undone}, {"faces_mended", snap.mended}, {"seconds", snap.seconds}};
}

Mesh fittedMesh(const PreparedFit& prepared, std::span<const glm::vec3> weldedPositions) {
  Mesh mesh = prepared.templateMesh;
  scatterWeldedPositions(prepared.welded.welding, weldedPositions, mesh.positions);
  mesh.normals = recomputeNormals(prepared.welded.welding, weldedPositions, prepared.welded.triangles);
  // Distances in the files' units.
  const float unit = prepared.frame ? 1.0f / prepared.frame->scale : 1.0f;
  if (prepared.frame)
    for (glm::vec3& p : mesh.positions) p = backToFile(*prepared.frame, p);
  // A per-vertex attribute from a distance measured at each welded vertex.
  const auto perVertex = [&](std::string name, const auto& distance) {
    std::vector<float> welded(weldedPositions.size());
    tbb::parallel_for(std::size_t(0), weldedPositions.size(),
                      [&](std::size_t v) { welded[v] = unit * distance(weldedPositions[v]); });
    ScalarAttribute attribute{std::move(name), std::vector<float>(mesh.vertexCount())};
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i) attribute.values[i] = welded[prepared.welded.welding.toWelded[i]];
    mesh.scalars.push_back(std::move(attribute));
  };
  std::erase_if(mesh.scalars, [](const ScalarAttribute& s) { return s.name == "_ERROR" || s.name == "_SUPPORT"; });
  perVertex("_ERROR", [&](const glm::vec3& p) { return prepared.target->closest(p).distance; });
  if (prepared.data) {
    const DataSupport support(*prepared.dataReference());
    perVertex("_SUPPORT", [&](const glm::vec3& p) { return support.distance(p); });
  }
  return mesh;
}

}  // namespace sdm
