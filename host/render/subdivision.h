#pragma once
// Splitting triangles for colouring: a value measured only at a fit's vertices misses a web, a
// face whose corners lie on the target while its middle spans empty space. Colouring a finer copy
// of the mesh, measured at its vertices too, shows it.
#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace sdm {

struct SubdividedMesh {
  std::vector<glm::vec3> positions;    // the original vertices first, in order, then new ones
  std::vector<glm::uvec3> triangles;   // same winding as their parent face
  std::vector<std::uint32_t> parentFace;  // the original face each triangle lies in
};

/// Each triangle split into 4^levels by its edge midpoints. Neighbours share their midpoints, so
/// the copy has no cracks; it lies exactly on the original faces.
SubdividedMesh subdivideMidpoints(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles, int levels);

/// Levels that keep the copy under about two million triangles: 2 for up to 100,000 faces, 1 up
/// to 500,000, 0 beyond.
int samplingLevelsFor(std::size_t faces);

}  // namespace sdm
