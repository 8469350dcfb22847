#pragma once
// Adjacency of a closed, manifold, consistently oriented triangle mesh (validated beforehand):
// each vertex's one-ring in counter-clockwise order, its faces, and each face's edge neighbours.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace sdm {

class MeshTopology {
 public:
  MeshTopology(std::size_t vertexCount, std::span<const glm::uvec3> triangles);

  std::size_t vertexCount() const { return ringStart_.size() - 1; }
  std::size_t faceCount() const { return faceNeighbours_.size(); }

  /// Neighbouring vertices of v, counter-clockwise seen from outside.
  std::span<const std::uint32_t> ring(std::uint32_t v) const {
    return {ring_.data() + ringStart_[v], ring_.data() + ringStart_[v + 1]};
  }
  /// Faces around v; face i of this list lies between ring(v)[i] and ring(v)[i + 1].
  std::span<const std::uint32_t> faces(std::uint32_t v) const {
    return {vertexFaces_.data() + ringStart_[v], vertexFaces_.data() + ringStart_[v + 1]};
  }
  /// The face across edge (t[k], t[k+1]) of face f.
  std::uint32_t faceAcross(std::uint32_t f, int k) const { return faceNeighbours_[f][k]; }
  /// Undirected edges as (smaller, larger) vertex pairs.
  const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges() const { return edges_; }

 private:
  std::vector<std::uint32_t> ringStart_;  // CSR offsets, vertexCount + 1
  std::vector<std::uint32_t> ring_;
  std::vector<std::uint32_t> vertexFaces_;
  std::vector<glm::uvec3> faceNeighbours_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_;
};

}  // namespace sdm
