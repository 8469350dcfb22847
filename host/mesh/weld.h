#pragma once
// Welding by exact position: the file may split a vertex (UV seams, STL's per-face corners);
// topology is always judged on the welded mesh.
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace sdm {

struct Welding {
  std::vector<std::uint32_t> toWelded;    // file vertex -> welded vertex
  std::vector<std::uint32_t> firstFileVertex;  // welded vertex -> its first file vertex
  std::size_t weldedCount() const { return firstFileVertex.size(); }
};

/// Groups vertices with bit-identical positions (+0 and -0 are one position). Welded vertices are
/// numbered in order of their first appearance, so an unsplit mesh keeps its numbering.
Welding weldByPosition(std::span<const glm::vec3> positions);

/// A plain indexed triangle mesh on welded vertices: the form the fitter and the validator use.
/// weld() joins vertices at one position only as far as the surface stays manifold there: vertices
/// that are split copies of one point (a UV seam) are joined, but two distinct vertices that merely
/// touch (a pinch, e.g. CGAL's cow.off) each keep their own fan of faces. A single file vertex whose
/// faces form two fans is left as it is, for validation to report.
struct WeldedMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
  Welding welding;
};

WeldedMesh weld(const Mesh& mesh);

/// Writes welded positions back onto every file vertex.
void scatterWeldedPositions(const Welding& welding, std::span<const glm::vec3> welded,
                            std::vector<glm::vec3>& filePositions);

}  // namespace sdm
