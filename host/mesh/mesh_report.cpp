#include "mesh/mesh_report.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/errors.h"
#include "geometry/triangle_geometry.h"
#include "mesh/weld.h"

namespace sdm {
namespace {

// Minimal union-find for connected components and vertex fans.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::uint32_t> parent_;
};

// One face side of an undirected edge, sortable so that equal edges are adjacent.
struct EdgeUse {
  std::uint64_t key;      // (min << 32) | max of the welded endpoints
  std::uint32_t face;
  bool forward;           // the face walks min -> max
  bool operator<(const EdgeUse& other) const { return key < other.key || (key == other.key && face < other.face); }
};

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

bool isFinite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// The mesh as its indices say, every vertex its own.
WeldedMesh asIndexed(const Mesh& mesh) {
  WeldedMesh indexed{mesh.positions, mesh.triangles, {}};
  indexed.welding.toWelded.resize(mesh.positions.size());
  std::iota(indexed.welding.toWelded.begin(), indexed.welding.toWelded.end(), 0u);
  indexed.welding.firstFileVertex = indexed.welding.toWelded;
  return indexed;
}

class Inspector {
 public:
  Inspector(const Mesh& mesh, MeshIdentity identity)
      : mesh_(mesh), welded_(identity == MeshIdentity::ByPosition ? weld(mesh) : asIndexed(mesh)) {}

  MeshReport run() {
    report_.vertices = mesh_.positions.size();
    report_.faces = mesh_.triangles.size();
    report_.distinctPositions = weldByPosition(mesh_.positions).weldedCount();
    report_.duplicateVertices = report_.vertices - report_.distinctPositions;
    checkCoordinates();
    if (report_.faces == 0) problem("no faces", "the mesh has " + std::to_string(report_.vertices) + " vertices and no triangles");
    checkFaces();
    checkEdges();
    checkVertexFans();
    checkComponents();
    checkTopologyType();
    return std::move(report_);
  }

 private:
  void problem(std::string what, std::string where) { report_.problems.push_back({std::move(what), std::move(where)}); }
  std::uint32_t fileVertex(std::uint32_t welded) const { return welded_.welding.firstFileVertex[welded]; }

  void checkCoordinates() {
    bool first = true;
    std::size_t firstBad = 0;
    for (std::size_t i = 0; i < mesh_.positions.size(); ++i) {
      const glm::vec3& p = mesh_.positions[i];
      if (!isFinite(p)) {
        if (report_.nonFiniteCoordinates++ == 0) firstBad = i;
        continue;
      }
      if (first) report_.boundsMin = report_.boundsMax = p, first = false;
      report_.boundsMin = glm::min(report_.boundsMin, p);
      report_.boundsMax = glm::max(report_.boundsMax, p);
    }
    if (report_.nonFiniteCoordinates > 0) {
      const glm::vec3& p = mesh_.positions[firstBad];
      std::ostringstream where;
      where << "vertex " << firstBad << " is (" << p.x << ", " << p.y << ", " << p.z << ")";
      if (report_.nonFiniteCoordinates > 1) where << "; " << report_.nonFiniteCoordinates << " vertices in all";
      problem("non-finite coordinates", where.str());
    }
  }

  void checkFaces() {
    std::size_t firstBad = 0;
    for (std::size_t f = 0; f < welded_.triangles.size(); ++f) {
      const glm::uvec3 t = welded_.triangles[f];
      const bool repeats = t.x == t.y || t.y == t.z || t.z == t.x;
      const bool thin = !repeats && isDegenerateTriangle(welded_.positions[t.x], welded_.positions[t.y], welded_.positions[t.z]);
      if (repeats || thin) {
        if (report_.degenerateFaces++ == 0) firstBad = f;
      }
    }
    if (report_.degenerateFaces > 0) {
      const glm::uvec3 t = mesh_.triangles[firstBad];
      std::ostringstream where;
      where << "face " << firstBad << " (vertices " << t.x << ", " << t.y << ", " << t.z << ") has no area";
      if (report_.degenerateFaces > 1) where << "; " << report_.degenerateFaces << " faces in all";
      problem("degenerate faces", where.str());
    }
  }

  void checkEdges() {
    uses_.reserve(welded_.triangles.size() * 3);
    for (std::uint32_t f = 0; f < welded_.triangles.size(); ++f) {
      const glm::uvec3 t = welded_.triangles[f];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        if (a == b) continue;
        uses_.push_back({edgeKey(a, b), f, a < b});
      }
    }
    std::sort(uses_.begin(), uses_.end());
    std::string firstBoundary, firstNonManifold, firstInconsistent;
    for (std::size_t i = 0; i < uses_.size();) {
      std::size_t j = i;
      while (j < uses_.size() && uses_[j].key == uses_[i].key) ++j;
      const std::size_t count = j - i;
      ++report_.edges;
      const auto a = static_cast<std::uint32_t>(uses_[i].key >> 32), b = static_cast<std::uint32_t>(uses_[i].key);
      const std::string edgeName = "vertices " + std::to_string(fileVertex(a)) + "-" + std::to_string(fileVertex(b));
      if (count == 1) {
        if (report_.boundaryEdges++ == 0) firstBoundary = edgeName + ", used only by face " + std::to_string(uses_[i].face);
      } else if (count > 2) {
        if (report_.nonManifoldEdges++ == 0) firstNonManifold = edgeName + ", shared by " + std::to_string(count) + " faces";
      } else if (uses_[i].forward == uses_[i + 1].forward) {
        if (report_.inconsistentEdges++ == 0)
          firstInconsistent = "faces " + std::to_string(uses_[i].face) + " and " + std::to_string(uses_[i + 1].face) +
                              " run the same way along " + edgeName;
      }
      i = j;
    }
    auto more = [](std::size_t n, const char* what) {
      return n > 1 ? "; " + std::to_string(n) + " " + what + " in all" : std::string();
    };
    if (report_.nonManifoldEdges) problem("non-manifold edge", firstNonManifold + more(report_.nonManifoldEdges, "such edges"));
    if (report_.inconsistentEdges)
      problem("inconsistent face orientation", firstInconsistent + more(report_.inconsistentEdges, "such edges"));
    if (report_.boundaryEdges)
      problem("open mesh: boundary edges", firstBoundary + more(report_.boundaryEdges, "boundary edges"));
  }

  // A vertex is manifold when its faces form one fan: connected through edges that contain it.
  void checkVertexFans() {
    const std::size_t n = welded_.positions.size();
    std::vector<std::uint32_t> start(n + 1, 0);
    for (const glm::uvec3& t : welded_.triangles)
      for (int k = 0; k < 3; ++k) ++start[t[k] + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<std::uint32_t> incident(start.back());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t f = 0; f < welded_.triangles.size(); ++f)
      for (int k = 0; k < 3; ++k) incident[fill[welded_.triangles[f][k]]++] = f;

    std::size_t firstBad = 0;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> spokes;  // (other vertex, local face)
    for (std::uint32_t v = 0; v < n; ++v) {
      const std::uint32_t begin = start[v], end = start[v + 1];
      if (begin == end) {
        ++report_.unreferencedVertices;
        continue;
      }
      // Faces sharing a spoke (edge v-w) belong to one fan.
      spokes.clear();
      for (std::uint32_t i = begin; i < end; ++i) {
        const glm::uvec3 t = welded_.triangles[incident[i]];
        for (int k = 0; k < 3; ++k)
          if (t[k] != v) spokes.emplace_back(t[k], i - begin);
      }
      std::sort(spokes.begin(), spokes.end());
      DisjointSets fans(end - begin);
      for (std::size_t s = 1; s < spokes.size(); ++s)
        if (spokes[s].first == spokes[s - 1].first) fans.unite(spokes[s].second, spokes[s - 1].second);
      std::size_t fanCount = 0;
      for (std::uint32_t i = 0; i < end - begin; ++i) fanCount += fans.find(i) == i;
      if (fanCount > 1 && report_.nonManifoldVertices++ == 0) firstBad = v;
    }
    report_.eulerCharacteristic = static_cast<long long>(n - report_.unreferencedVertices) -
                                  static_cast<long long>(report_.edges) + static_cast<long long>(report_.faces);
    if (report_.nonManifoldVertices)
      problem("non-manifold vertex",
              "vertex " + std::to_string(fileVertex(static_cast<std::uint32_t>(firstBad))) + " joins separate fans of faces" +
                  (report_.nonManifoldVertices > 1 ? "; " + std::to_string(report_.nonManifoldVertices) + " such vertices in all" : ""));
  }

  void checkComponents() {
    const std::size_t n = welded_.positions.size();
    DisjointSets sets(n);
    std::vector<bool> used(n, false);
    for (const glm::uvec3& t : welded_.triangles) {
      sets.unite(t.x, t.y);
      sets.unite(t.y, t.z);
      used[t.x] = used[t.y] = used[t.z] = true;
    }
    std::vector<std::uint32_t> faceCountByRoot(n, 0);
    for (const glm::uvec3& t : welded_.triangles) ++faceCountByRoot[sets.find(t.x)];
    std::vector<std::uint32_t> sizes;
    for (std::uint32_t v = 0; v < n; ++v)
      if (used[v] && sets.find(v) == v) sizes.push_back(faceCountByRoot[v]);
    report_.components = sizes.size();
    if (sizes.size() > 1) {
      std::sort(sizes.rbegin(), sizes.rend());
      std::string where = std::to_string(sizes.size()) + " separate pieces; face counts " + std::to_string(sizes[0]);
      for (std::size_t i = 1; i < std::min<std::size_t>(sizes.size(), 4); ++i) where += ", " + std::to_string(sizes[i]);
      if (sizes.size() > 4) where += ", ...";
      problem("more than one component", where);
    }
    if (report_.unreferencedVertices > 0)
      problem("unreferenced vertices", std::to_string(report_.unreferencedVertices) + " vertices are used by no face");
  }

  void checkTopologyType() {
    const bool closedManifold = report_.faces > 0 && report_.boundaryEdges == 0 && report_.nonManifoldEdges == 0 &&
                                report_.nonManifoldVertices == 0 && report_.inconsistentEdges == 0 &&
                                report_.degenerateFaces == 0;
    if (!closedManifold) return;
    if (report_.components == 1) {
      report_.genus = (2 - report_.eulerCharacteristic) / 2;
      if (*report_.genus != 0)
        problem("not genus 0", "genus " + std::to_string(*report_.genus) + " (Euler characteristic " +
                                   std::to_string(report_.eulerCharacteristic) + "); sdm fits sphere-like surfaces only");
    }
    if (report_.nonFiniteCoordinates > 0) return;
    // Signed volume by the divergence theorem, about the bounding-box centre for precision.
    const glm::dvec3 centre = 0.5 * (glm::dvec3(report_.boundsMin) + glm::dvec3(report_.boundsMax));
    double volume = 0.0;
    for (const glm::uvec3& t : welded_.triangles) {
      const glm::dvec3 a = glm::dvec3(welded_.positions[t.x]) - centre;
      const glm::dvec3 b = glm::dvec3(welded_.positions[t.y]) - centre;
      const glm::dvec3 c = glm::dvec3(welded_.positions[t.z]) - centre;
      volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    report_.signedVolume = volume;
    if (volume <= 0.0) {
      std::ostringstream where;
      where << "signed volume " << volume << "; the faces are wound clockwise seen from outside";
      problem("faces point inward", where.str());
    }
  }

  const Mesh& mesh_;
  WeldedMesh welded_;
  MeshReport report_;
  std::vector<EdgeUse> uses_;
};

}  // namespace

double MeshReport::diagonal() const { return glm::length(glm::dvec3(boundsMax) - glm::dvec3(boundsMin)); }

MeshReport inspectMesh(const Mesh& mesh, MeshIdentity identity) { return Inspector(mesh, identity).run(); }

std::string firstProblemLine(const MeshReport& report, const std::string& label) {
  if (report.problems.empty()) return {};
  const MeshProblem& first = report.problems.front();
  return label + ": " + first.what + " (" + first.where + ")";
}

void requireFittable(const Mesh& mesh, const std::string& label) {
  const MeshReport report = inspectMesh(mesh);
  if (!report.fittable()) throw TopologyError(firstProblemLine(report, label));
}

}  // namespace sdm
