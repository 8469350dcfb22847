#include "geometry/mesh_topology.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace sdm {

MeshTopology::MeshTopology(std::size_t vertexCount, std::span<const glm::uvec3> triangles)
    : ringStart_(vertexCount + 1, 0), faceNeighbours_(triangles.size()) {
  for (const glm::uvec3& t : triangles)
    for (int k = 0; k < 3; ++k) ++ringStart_[t[k] + 1];
  std::partial_sum(ringStart_.begin(), ringStart_.end(), ringStart_.begin());

  // Directed edge (a -> b) of face f, corner k: sorted for lookup of the opposite half-edge.
  struct HalfEdge {
    std::uint64_t key;
    std::uint32_t face;
    int corner;
  };
  std::vector<HalfEdge> halfEdges;
  halfEdges.reserve(triangles.size() * 3);
  for (std::uint32_t f = 0; f < triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      halfEdges.push_back({(std::uint64_t(triangles[f][k]) << 32) | triangles[f][(k + 1) % 3], f, k});
  std::sort(halfEdges.begin(), halfEdges.end(), [](const HalfEdge& a, const HalfEdge& b) { return a.key < b.key; });
  auto findHalfEdge = [&](std::uint32_t a, std::uint32_t b) -> const HalfEdge& {
    const std::uint64_t key = (std::uint64_t(a) << 32) | b;
    auto it = std::lower_bound(halfEdges.begin(), halfEdges.end(), key,
                               [](const HalfEdge& h, std::uint64_t k) { return h.key < k; });
    if (it == halfEdges.end() || it->key != key)
      throw std::logic_error("MeshTopology: mesh is not closed and consistently oriented at edge " + std::to_string(a) +
                             "-" + std::to_string(b));
    return *it;
  };
  for (const HalfEdge& h : halfEdges) {
    const auto a = static_cast<std::uint32_t>(h.key >> 32), b = static_cast<std::uint32_t>(h.key);
    faceNeighbours_[h.face][h.corner] = findHalfEdge(b, a).face;
    if (a < b) edges_.emplace_back(a, b);
  }

  // One-ring in counter-clockwise order, walking from any face: face (v, a, b) contributes a, and
  // the next face around v is the one across its edge b -> v (it holds v -> b and contributes b).
  ring_.resize(ringStart_.back());
  vertexFaces_.resize(ringStart_.back());
  std::vector<std::uint32_t> anyFace(vertexCount, UINT32_MAX);
  for (std::uint32_t f = 0; f < triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) anyFace[triangles[f][k]] = f;
  for (std::uint32_t v = 0; v < vertexCount; ++v) {
    const std::uint32_t count = ringStart_[v + 1] - ringStart_[v];
    if (count == 0) continue;
    std::uint32_t face = anyFace[v];
    for (std::uint32_t i = 0; i < count; ++i) {
      const glm::uvec3 t = triangles[face];
      const int k = t.x == v ? 0 : (t.y == v ? 1 : 2);
      const std::uint32_t next = t[(k + 1) % 3];
      ring_[ringStart_[v] + i] = next;
      vertexFaces_[ringStart_[v] + i] = face;
      face = faceNeighbours_[face][(k + 2) % 3];
    }
  }
}

}  // namespace sdm
