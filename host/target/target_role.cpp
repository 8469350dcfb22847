#include "target/target_role.h"

#include <cmath>
#include <numeric>
#include <unordered_map>

#include "mesh/weld.h"
#include "target/target_preparation.h"

namespace sdm {
namespace {

std::string counted(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Boundary cycles of the position-welded mesh: the connected groups of edges that have one face.
std::size_t boundaryCycles(const Mesh& mesh) {
  const WeldedMesh welded = weld(mesh);
  std::unordered_map<std::uint64_t, std::uint32_t> uses;
  for (const glm::uvec3& t : welded.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      ++uses[(std::uint64_t(std::min(a, b)) << 32) | std::max(a, b)];
    }
  std::vector<std::uint32_t> parent(welded.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&parent](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::uint8_t> onBorder(welded.positions.size(), 0);
  for (const auto& [key, count] : uses) {
    if (count != 1) continue;
    const std::uint32_t a = std::uint32_t(key >> 32), b = std::uint32_t(key & 0xffffffffu);
    onBorder[a] = onBorder[b] = 1;
    parent[find(a)] = find(b);
  }
  std::size_t cycles = 0;
  for (std::uint32_t v = 0; v < parent.size(); ++v) cycles += onBorder[v] && find(v) == v;
  return cycles;
}

}  // namespace

std::string TargetRole::summary() const {
  if (!usable) return "no (" + problem + ")";
  if (work.empty()) return "yes (ready as it is)";
  std::string text = "yes (";
  for (std::size_t i = 0; i < work.size(); ++i) text += (i ? ", " : "") + work[i];
  return text + ")";
}

TargetRole assessTarget(const Mesh& mesh, const MeshReport& report) {
  TargetRole role;
  std::vector<glm::vec3> finite;
  const Welding welding = weldByPosition(mesh.positions);
  finite.reserve(welding.weldedCount());
  for (std::uint32_t w = 0; w < welding.weldedCount(); ++w) {
    const glm::vec3& p = mesh.positions[welding.firstFileVertex[w]];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) finite.push_back(p);
  }
  role.problem = targetPointsProblem(finite);
  role.usable = role.problem.empty();
  if (!role.usable) return role;
  if (report.nonFiniteCoordinates) role.work.push_back(counted(report.nonFiniteCoordinates, "non-finite vertex", "non-finite vertices") + " to drop");
  role.pointCloud = report.faces == 0 || report.degenerateFaces == report.faces;
  if (role.pointCloud) {
    role.work.push_back("a point cloud of " + std::to_string(finite.size()) + " points: " +
                        (mesh.normals.size() == mesh.positions.size() ? "" : "normals to estimate, ") + "surface to reconstruct");
    return role;
  }
  if (report.fittable()) return role;
  if (report.degenerateFaces) role.work.push_back(counted(report.degenerateFaces, "degenerate face", "degenerate faces") + " to drop");
  if (report.duplicateVertices) role.work.push_back(counted(report.duplicateVertices, "duplicate vertex", "duplicate vertices") + " to weld");
  if (report.nonManifoldEdges || report.nonManifoldVertices)
    role.work.push_back(counted(report.nonManifoldEdges + report.nonManifoldVertices, "non-manifold edge or vertex",
                                "non-manifold edges and vertices") + " to split");
  if (report.inconsistentEdges) role.work.push_back("orientation to make consistent");
  if (report.components > 1) role.work.push_back(counted(report.components, "piece", "pieces") + " to keep or wrap together");
  role.holes = boundaryCycles(mesh);
  if (role.holes) role.work.push_back(counted(role.holes, "hole", "holes") + " to close");
  if (report.genus && *report.genus > 0) role.work.push_back("genus " + std::to_string(*report.genus) + ": handles to cut");
  if (report.signedVolume && *report.signedVolume < 0 && !report.inconsistentEdges) role.work.push_back("to turn outward");
  return role;
}

}  // namespace sdm
