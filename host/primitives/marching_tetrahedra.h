#pragma once
// Marching tetrahedra over a regular grid: the zero set of sampled values as a triangle mesh.
//
// Each grid cube is split into six tetrahedra around its main diagonal (the Freudenthal/Kuhn
// split, the same in every cube so neighbouring cubes agree on their shared face diagonals). The
// zero set of the piecewise-linear interpolant over such a tetrahedral mesh is a closed 2-manifold
// whenever no sample is exactly zero and the outermost samples are positive, so the output is
// watertight and manifold by construction, unlike marching cubes with its ambiguous faces.
#include <glm/vec3.hpp>
#include <vector>

namespace sdm {

struct ScalarGrid {
  glm::dvec3 origin{0.0};
  double spacing = 1.0;
  glm::ivec3 samples{0};       // grid points per axis
  std::vector<double> values;  // x fastest, then y, then z; negative inside

  double& at(int i, int j, int k) {
    return values[(static_cast<std::size_t>(k) * samples.y + j) * samples.x + i];
  }
  double at(int i, int j, int k) const {
    return values[(static_cast<std::size_t>(k) * samples.y + j) * samples.x + i];
  }
};

struct PolygonMesh {
  std::vector<glm::dvec3> positions;
  std::vector<glm::uvec3> triangles;  // counter-clockwise seen from the positive side
};

/// Polygonizes the zero set. Samples closer to zero than a small fraction of the spacing count as
/// slightly positive, so no output vertex sits on (or next to) a grid point and no two coincide.
/// The boundary samples of the grid must be positive for the result to be closed.
PolygonMesh marchingTetrahedra(const ScalarGrid& grid);

}  // namespace sdm
