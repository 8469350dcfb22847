#include "param/progressive_mesh.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <queue>
#include <stdexcept>

namespace sdm {
namespace {

class Simplifier {
 public:
  Simplifier(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles)
      : positions_(positions), faces_(triangles.begin(), triangles.end()), faceAlive_(triangles.size(), 1),
        vertexFaces_(positions.size()), vertexAlive_(positions.size(), 0), stamp_(positions.size(), 0) {
    for (std::uint32_t f = 0; f < faces_.size(); ++f)
      for (int k = 0; k < 3; ++k) vertexFaces_[faces_[f][k]].push_back(f);
    for (std::uint32_t v = 0; v < positions.size(); ++v)
      if (!vertexFaces_[v].empty()) vertexAlive_[v] = 1, ++aliveCount_;
  }

  ProgressiveMesh run() {
    ProgressiveMesh result;
    for (std::uint32_t f = 0; f < faces_.size(); ++f)
      for (int k = 0; k < 3; ++k) push(faces_[f][k], faces_[f][(k + 1) % 3]);
    while (aliveCount_ > 4) {
      if (queue_.empty() && !refill()) throw std::logic_error("simplifyToTetrahedron: no collapsible edge left (not a sphere?)");
      const Candidate c = queue_.top();
      queue_.pop();
      if (!vertexAlive_[c.a] || !vertexAlive_[c.b] || stamp_[c.a] != c.stampA || stamp_[c.b] != c.stampB) continue;
      // Remove the endpoint with fewer faces: keeps valences moderate.
      std::uint32_t u = c.a, v = c.b;
      if (vertexFaces_[u].size() > vertexFaces_[v].size()) std::swap(u, v);
      if (!collapsible(u, v)) continue;
      result.collapses.push_back(collapse(u, v));
    }
    for (std::uint32_t f = 0; f < faces_.size(); ++f)
      if (faceAlive_[f]) result.baseFaces.push_back(faces_[f]), result.baseFaceIndices.push_back(f);
    int k = 0;
    for (std::uint32_t v = 0; v < vertexAlive_.size(); ++v)
      if (vertexAlive_[v]) result.baseVertices[std::size_t(k++)] = v;
    return result;
  }

 private:
  struct Candidate {
    float length;
    std::uint32_t a, b, stampA, stampB;
    bool operator<(const Candidate& o) const {
      return length > o.length || (length == o.length && (a > o.a || (a == o.a && b > o.b)));
    }
  };

  void push(std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    queue_.push({glm::length(positions_[a] - positions_[b]), a, b, stamp_[a], stamp_[b]});
  }

  // Re-queues every edge (used only if the queue ran dry with stale entries).
  bool refill() {
    for (std::uint32_t f = 0; f < faces_.size(); ++f)
      if (faceAlive_[f])
        for (int k = 0; k < 3; ++k) {
          ++stamp_[faces_[f][k]];
        }
    for (std::uint32_t f = 0; f < faces_.size(); ++f)
      if (faceAlive_[f])
        for (int k = 0; k < 3; ++k) push(faces_[f][k], faces_[f][(k + 1) % 3]);
    if (++refills_ > 3) return false;
    return !queue_.empty();
  }

  std::vector<std::uint32_t> neighbours(std::uint32_t v) const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t f : vertexFaces_[v])
      for (int k = 0; k < 3; ++k)
        if (faces_[f][k] != v) out.push_back(faces_[f][k]);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  bool collapsible(std::uint32_t u, std::uint32_t v) const {
    const auto nu = neighbours(u), nv = neighbours(v);
    if (!std::binary_search(nu.begin(), nu.end(), v)) return false;
    std::vector<std::uint32_t> common;
    std::set_intersection(nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
    return common.size() == 2;
  }

  EdgeCollapse collapse(std::uint32_t u, std::uint32_t v) {
    EdgeCollapse record;
    record.removed = u;
    record.kept = v;
    int deleted = 0;
    for (std::uint32_t f : vertexFaces_[u]) {
      glm::uvec3& t = faces_[f];
      if (t.x == v || t.y == v || t.z == v) {
        record.deletedFaces[std::size_t(deleted++)] = f;
        faceAlive_[f] = 0;
        for (int k = 0; k < 3; ++k)
          if (t[k] != u) std::erase(vertexFaces_[t[k]], f);
      } else {
        for (int k = 0; k < 3; ++k)
          if (t[k] == u) t[k] = v;
        record.changedFaces.push_back(f);
        vertexFaces_[v].push_back(f);
      }
    }
    if (deleted != 2) throw std::logic_error("simplifyToTetrahedron: edge is not shared by two faces");
    vertexFaces_[u].clear();
    vertexAlive_[u] = 0;
    --aliveCount_;
    // Only v's edges changed length; other queued edges are re-checked for the link condition
    // when they come up.
    ++stamp_[v];
    for (std::uint32_t w : neighbours(v)) push(v, w);
    return record;
  }

  std::span<const glm::vec3> positions_;
  std::vector<glm::uvec3> faces_;
  std::vector<std::uint8_t> faceAlive_;
  std::vector<std::vector<std::uint32_t>> vertexFaces_;
  std::vector<std::uint8_t> vertexAlive_;
  std::vector<std::uint32_t> stamp_;
  std::size_t aliveCount_ = 0;
  int refills_ = 0;
  std::priority_queue<Candidate> queue_;
};

}  // namespace

ProgressiveMesh simplifyToTetrahedron(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles) {
  return Simplifier(positions, triangles).run();
}

}  // namespace sdm
