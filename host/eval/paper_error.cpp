#include "eval/paper_error.h"

#include <tbb/parallel_for.h>

#include <stdexcept>
#include <vector>

#include "fit/energy_minimization.h"
#include "fit/fit_kernels.h"
#include "geometry/mesh_topology.h"

namespace sdm {
namespace {

// Eq. 3 on plain incidence, for meshes MeshTopology refuses (open or inconsistently oriented):
// the same sum as errorD(), which only needs each vertex's faces.
double errorDByIncidence(std::size_t vertexCount, std::span<const glm::uvec3> triangles,
                         const FaceCorrespondences& correspondences, std::span<const float> faceSums) {
  std::vector<double> sums(vertexCount, 0.0);
  std::vector<std::uint32_t> faceCounts(vertexCount, 0);
  for (std::uint32_t f = 0; f < triangles.size(); ++f) {
    const std::uint32_t count = correspondences.start[f + 1] - correspondences.start[f];
    for (int k = 0; k < 3; ++k) {
      ++faceCounts[triangles[f][k]];
      if (count > 0) sums[triangles[f][k]] += double(faceSums[f]) / double(count);
    }
  }
  double d = 0.0;
  for (std::size_t v = 0; v < vertexCount; ++v)
    if (faceCounts[v] > 0) d += sums[v] / (3.0 * double(faceCounts[v]));
  return d;
}

}  // namespace

double paperErrorD(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                   const TargetSurface& target, float maxDistance) {
  const FaceCorrespondences correspondences =
      correspondFaces(positions, triangles, target.controlPoints().positions, maxDistance);
  std::vector<float> sums(triangles.size(), 0.0f);
  tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t f) {
    const glm::uvec3 t = triangles[f];
    float sum = 0.0f;
    for (std::uint32_t i = correspondences.start[f]; i < correspondences.start[f + 1]; ++i) {
      const float h = kernels::planeDistance(correspondences.points[i], positions[t.x], positions[t.y], positions[t.z]);
      sum += h * h;
    }
    sums[f] = sum;
  });
  try {
    return errorD(MeshTopology(positions.size(), triangles), correspondences, sums);
  } catch (const std::logic_error&) {
    return errorDByIncidence(positions.size(), triangles, correspondences, sums);
  }
}

}  // namespace sdm
