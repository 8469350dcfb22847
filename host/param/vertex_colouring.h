#pragma once
// Vertex colouring for parallel Gauss-Seidel: vertices of one colour share no edge, so they can
// move at the same time without reading each other, and the result does not depend on threads.
#include <cstdint>
#include <vector>

#include "geometry/mesh_topology.h"

namespace sdm {

/// Greedy colouring in vertex order (deterministic). Vertices grouped by colour.
std::vector<std::vector<std::uint32_t>> colourVertices(const MeshTopology& topology);

}  // namespace sdm
