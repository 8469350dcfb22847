// sdm info FILE: the validation report, and whether the mesh can be fitted.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.h"
#include "core/errors.h"
#include "geometry/self_intersection.h"
#include "io/mesh_io.h"
#include "mesh/mesh_report.h"
#include "mesh/weld.h"
#include "target/target_role.h"

namespace sdm::cli {
namespace {

struct InfoOptions {
  std::string file;
  bool json = false;
  std::string role = "any";  // which role decides the exit code: any, template or target
};

// Pairs of faces that meet without sharing a vertex, on the position-welded mesh (as `sdm eval`
// counts them): where a surface crosses itself, a fit that lies on it crosses too. Nothing for a
// point cloud or a mesh with non-finite coordinates.
std::optional<std::size_t> selfCrossingPairs(const Mesh& mesh, const MeshReport& r) {
  if (r.faces == 0 || r.nonFiniteCoordinates > 0) return std::nullopt;
  const WeldedMesh welded = weld(mesh);
  return findSelfIntersections(TriangleScene(welded.positions, welded.triangles)).size();
}

std::string templateVerdict(const MeshReport& r) {
  return r.fittable() ? "yes" : "no: " + r.problems.front().what + " (" + r.problems.front().where + ")";
}

std::string formatName(MeshFormat format) {
  switch (format) {
    case MeshFormat::Gltf: return "glTF";
    case MeshFormat::Glb: return "GLB";
    case MeshFormat::Obj: return "OBJ";
    case MeshFormat::Ply: return "PLY";
    case MeshFormat::Off: return "OFF";
    case MeshFormat::Stl: return "STL";
  }
  return "?";
}

std::string vec(const glm::vec3& v) {
  std::ostringstream out;
  out.precision(6);
  out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return out.str();
}

void printText(const MeshReport& r, std::optional<std::size_t> crossings, const TargetRole& target,
               const InfoOptions& options, MeshFormat format) {
  auto row = [](const char* key, const std::string& value) { std::printf("%-16s %s\n", key, value.c_str()); };
  row("file", options.file + " (" + formatName(format) + ")");
  row("vertices", std::to_string(r.vertices) + " (" + std::to_string(r.distinctPositions) + " distinct positions, " +
                      std::to_string(r.duplicateVertices) + " duplicates)");
  row("faces", std::to_string(r.faces));
  std::ostringstream diagonal;
  diagonal << r.diagonal();
  row("bounding box", vec(r.boundsMin) + " .. " + vec(r.boundsMax) + ", diagonal " + diagonal.str());
  row("components", std::to_string(r.components));
  row("boundary edges", std::to_string(r.boundaryEdges));
  row("non-manifold", std::to_string(r.nonManifoldEdges) + " edges, " + std::to_string(r.nonManifoldVertices) + " vertices");
  std::string orientation = r.inconsistentEdges ? std::to_string(r.inconsistentEdges) + " edges inconsistent" : "consistent";
  if (r.signedVolume) {
    std::ostringstream volume;
    volume << *r.signedVolume;
    orientation += (*r.signedVolume > 0 ? ", outward (signed volume " : ", inward (signed volume ") + volume.str() + ")";
  }
  row("orientation", orientation);
  row("euler", std::to_string(r.eulerCharacteristic));
  row("genus", r.genus ? std::to_string(*r.genus) : std::string("undefined (not a closed connected manifold)"));
  row("degenerate", std::to_string(r.degenerateFaces) + " faces");
  row("non-finite", std::to_string(r.nonFiniteCoordinates) + " vertices");
  row("unreferenced", std::to_string(r.unreferencedVertices) + " vertices");
  if (crossings) {
    // What a fit onto it can do there (docs/fitting.md, "Where the target crosses itself").
    const std::string fitThere =
        " (a fit that lies on it crosses there too; sdm fit --finish-sparse-at-crossings can span such places with larger faces)";
    row("self-crossing", *crossings == 0   ? std::string("none")
                         : *crossings == 1 ? "1 face pair meets" + fitThere
                                           : std::to_string(*crossings) + " face pairs meet" + fitThere);
  }
  row("as template", templateVerdict(r));
  row("as target", target.summary());
}

void printJson(const MeshReport& r, std::optional<std::size_t> crossings, const TargetRole& target,
               const InfoOptions& options, MeshFormat format) {
  nlohmann::json j;
  j["file"] = options.file;
  j["format"] = formatName(format);
  j["vertices"] = r.vertices;
  j["distinct_positions"] = r.distinctPositions;
  j["duplicate_vertices"] = r.duplicateVertices;
  j["faces"] = r.faces;
  j["bounds_min"] = {r.boundsMin.x, r.boundsMin.y, r.boundsMin.z};
  j["bounds_max"] = {r.boundsMax.x, r.boundsMax.y, r.boundsMax.z};
  j["diagonal"] = r.diagonal();
  j["components"] = r.components;
  j["edges"] = r.edges;
  j["boundary_edges"] = r.boundaryEdges;
  j["non_manifold_edges"] = r.nonManifoldEdges;
  j["non_manifold_vertices"] = r.nonManifoldVertices;
  j["inconsistent_edges"] = r.inconsistentEdges;
  j["euler_characteristic"] = r.eulerCharacteristic;
  j["genus"] = r.genus ? nlohmann::json(*r.genus) : nlohmann::json(nullptr);
  j["signed_volume"] = r.signedVolume ? nlohmann::json(*r.signedVolume) : nlohmann::json(nullptr);
  j["degenerate_faces"] = r.degenerateFaces;
  j["non_finite_vertices"] = r.nonFiniteCoordinates;
  j["unreferenced_vertices"] = r.unreferencedVertices;
  j["self_intersecting_pairs"] = crossings ? nlohmann::json(*crossings) : nlohmann::json(nullptr);
  j["fittable"] = r.fittable();  // as a template
  j["problems"] = nlohmann::json::array();
  for (const MeshProblem& p : r.problems) j["problems"].push_back({{"what", p.what}, {"where", p.where}});
  j["as_template"] = {{"usable", r.fittable()}, {"summary", templateVerdict(r)}};
  j["as_target"] = {{"usable", target.usable},  {"summary", target.summary()}, {"work", target.work},
                    {"holes", target.holes},    {"point_cloud", target.pointCloud}};
  if (!target.usable) j["as_target"]["problem"] = target.problem;
  std::cout << j.dump(2) << "\n";
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* command = app.add_subcommand(
      "info", "Validate a mesh or point cloud and say what it can be: a template (a closed genus-0 manifold) and a target "
              "(anything with points to fit). Exit 0 when it can be one (the one --role names), else 2");
  command->add_option("FILE", options->file, "Mesh or point-cloud file (.gltf .glb .obj .ply .off .stl)")->required();
  command->add_flag("--json", options->json, "Print the report as JSON");
  command->add_option("--role", options->role, "Which role decides the exit code: any (default), template or target")
      ->check(CLI::IsMember({"any", "template", "target"}));
  command->callback([options] {
    const MeshFormat format = formatFromPath(options->file);
    const Mesh mesh = readMesh(options->file);
    const MeshReport report = inspectMesh(mesh);
    const TargetRole target = assessTarget(mesh, report);
    const std::optional<std::size_t> crossings = selfCrossingPairs(mesh, report);
    if (options->json) printJson(report, crossings, target, *options, format);
    else printText(report, crossings, target, *options, format);
    const std::string templateLine = firstProblemLine(report, options->file);
    const std::string targetLine = target.usable ? "" : options->file + ": " + target.problem + " (nothing to fit)";
    if (options->role == "template" && !report.fittable()) throw InputError(templateLine);
    if (options->role == "target" && !target.usable) throw InputError(targetLine);
    if (options->role == "any" && !report.fittable() && !target.usable) throw InputError(targetLine);
  });
}

}  // namespace sdm::cli
