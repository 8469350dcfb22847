#pragma once
// How much a deformation distorts each triangle, from the source (e.g. the template before the
// fit) to the output (the fitted mesh) with the same triangles: angles, relative areas, and the
// anisotropy of the 2D map between the two triangles.
#include <span>

#include <glm/vec3.hpp>

namespace sdm {

/// Means are weighted by source face area; angles in degrees. A mesh against itself gives
/// 0, 0, 0, 0, 1, 1.
struct Distortion {
  double meanAngleError = 0, maxAngleError = 0;  // mean over the 3 corners of |angle_out - angle_src|
  double meanAreaLog = 0, maxAreaLog = 0;        // |log((A_out / sum A_out) / (A_src / sum A_src))|
  double meanConformal = 1, maxConformal = 1;    // sigma1 / sigma2 of the Jacobian, >= 1
};

/// Per face, the linear map taking the source triangle to the output triangle, each in its own
/// plane (the 2x2 Jacobian J = O S^-1 of the edge matrices in orthonormal in-plane frames).
/// Faces degenerate in either mesh (isDegenerateTriangle) have no such map and are left out.
/// `source` and `output` have one position per vertex of `triangles`.
Distortion measureDistortion(std::span<const glm::vec3> source, std::span<const glm::vec3> output,
                             std::span<const glm::uvec3> triangles);

}  // namespace sdm
