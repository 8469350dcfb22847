#pragma once
// Edge-collapse simplification of a closed genus-0 triangle mesh down to a tetrahedron, recording
// every collapse so that it can be undone one vertex at a time (Hoppe's progressive meshes). The
// spherical embedding (sphere_embedding.h) embeds the tetrahedron and undoes the collapses.
//
// A collapse of edge (u, v) removes u: faces with both u and v disappear, u becomes v in the rest.
// It is allowed only when the links of u and v share exactly the two vertices opposite the edge
// (the link condition), which keeps the mesh a triangulated sphere at every step.
#include <array>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace sdm {

struct EdgeCollapse {
  std::uint32_t removed = 0;  // u
  std::uint32_t kept = 0;     // v
  std::array<std::uint32_t, 2> deletedFaces{};
  std::vector<std::uint32_t> changedFaces;  // faces where u was replaced by v
};

struct ProgressiveMesh {
  std::vector<glm::uvec3> baseFaces;  // the faces (by index into the input) alive at the base, as they read there
  std::vector<std::uint32_t> baseFaceIndices;
  std::array<std::uint32_t, 4> baseVertices{};
  std::vector<EdgeCollapse> collapses;  // in the order they were done
};

/// Collapses shortest edges first. Throws std::logic_error if the mesh is not a triangulated
/// sphere (validate first).
ProgressiveMesh simplifyToTetrahedron(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles);

}  // namespace sdm
