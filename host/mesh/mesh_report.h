#pragma once
// Validation: what `sdm info` prints and what the fitter refuses.
//
// A mesh can be fitted when it is finite, has faces, no degenerate faces, is edge- and
// vertex-manifold, consistently oriented with outward normals, closed, one component and genus 0.
// Topology is judged on the position-welded mesh; indices in messages are the file's.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace sdm {

struct MeshProblem {
  std::string what;   // "non-manifold edge"
  std::string where;  // "vertices 12-57, shared by 3 faces"
};

struct MeshReport {
  std::size_t vertices = 0;           // as in the file
  std::size_t distinctPositions = 0;  // distinct vertex positions
  std::size_t duplicateVertices = 0;  // vertices - distinctPositions
  std::size_t faces = 0;
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
  std::size_t nonFiniteCoordinates = 0;  // vertices with a NaN or Inf coordinate
  std::size_t degenerateFaces = 0;       // repeated vertex or (nearly) zero area
  std::size_t unreferencedVertices = 0;  // welded vertices no face uses
  std::size_t edges = 0;
  std::size_t boundaryEdges = 0;
  std::size_t nonManifoldEdges = 0;
  std::size_t inconsistentEdges = 0;     // two faces traverse the edge the same way
  std::size_t nonManifoldVertices = 0;   // faces around the vertex form more than one fan
  std::size_t components = 0;
  long long eulerCharacteristic = 0;     // V - E + F over referenced welded vertices
  std::optional<long long> genus;        // when closed, manifold, oriented and connected
  std::optional<double> signedVolume;    // when closed
  std::vector<MeshProblem> problems;     // why it cannot be fitted, most basic first

  bool fittable() const { return problems.empty(); }
  double diagonal() const;
};

/// Which vertices are one: those at one position (a file's split vertices, welded as the fit
/// welds them), or only those with one index (a surface made in memory, where two vertices may
/// touch without being joined, e.g. a pinch that orienting split apart).
enum class MeshIdentity { ByPosition, ByIndex };

/// Inspects a mesh. Never throws on bad geometry: everything wrong ends up in `problems`.
MeshReport inspectMesh(const Mesh& mesh, MeshIdentity identity = MeshIdentity::ByPosition);

/// "FILE: what is wrong (where)" for the first problem, or an empty string when fittable.
std::string firstProblemLine(const MeshReport& report, const std::string& label);

/// Throws TopologyError with firstProblemLine() if the mesh cannot be fitted.
void requireFittable(const Mesh& mesh, const std::string& label);

}  // namespace sdm
