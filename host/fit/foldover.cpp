#include "fit/foldover.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <mutex>

#include "geometry/ring_neighbourhood.h"
#include "geometry/triangle_geometry.h"
#include "geometry/triangle_scene.h"

namespace sdm {

std::vector<std::uint32_t> foldedVertices(const MeshTopology& topology, std::span<const glm::uvec3> triangles,
                                          std::span<const glm::vec3> positions, float reach, std::uint32_t rings) {
  const TriangleScene scene(positions, triangles);
  std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
  for (const glm::uvec3& t : triangles) {
    const glm::vec3 n = triangleAreaVector(positions[t.x], positions[t.y], positions[t.z]);
    normals[t.x] += n, normals[t.y] += n, normals[t.z] += n;
  }
  std::vector<std::uint8_t> folded(positions.size(), 0);
  tbb::enumerable_thread_specific<RingNeighbourhood> searches([&] { return RingNeighbourhood(topology); });
  tbb::enumerable_thread_specific<std::vector<RingMember>> scratch;
  tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t v) {
    const float length = glm::length(normals[v]);
    if (!(length > 0.0f)) {
      folded[v] = 1;  // its faces cancel out: as folded as a vertex can be
      return;
    }
    const glm::vec3 direction = normals[v] / length;
    const float start = 1e-4f * reach;
    for (const float sign : {1.0f, -1.0f}) {
      const RayHit hit = scene.intersect(positions[v], sign * direction, start, reach);
      if (!hit.valid) continue;
      const glm::uvec3 t = triangles[hit.face];
      if (t.x == v || t.y == v || t.z == v) continue;  // one of its own faces
      auto& members = scratch.local();
      searches.local().collect(std::uint32_t(v), rings, members);
      for (const RingMember& m : members)
        if (m.vertex == t.x || m.vertex == t.y || m.vertex == t.z) {
          folded[v] = 1;
          return;
        }
    }
  });
  std::vector<std::uint32_t> result;
  for (std::uint32_t v = 0; v < positions.size(); ++v)
    if (folded[v]) result.push_back(v);
  return result;
}

std::vector<std::uint32_t> flippedFaces(std::span<const glm::uvec3> triangles, std::span<const glm::vec3> positions,
                                        const TargetSurface& target) {
  std::vector<std::uint8_t> flipped(triangles.size(), 0);
  tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t f) {
    const glm::uvec3 t = triangles[f];
    const glm::vec3 n = triangleAreaVector(positions[t.x], positions[t.y], positions[t.z]);
    const glm::vec3 centre = (positions[t.x] + positions[t.y] + positions[t.z]) / 3.0f;
    const TargetPoint closest = target.closest(centre);
    flipped[f] = !(glm::dot(n, closest.normal) > 0.0f);
  });
  std::vector<std::uint32_t> result;
  for (std::uint32_t f = 0; f < triangles.size(); ++f)
    if (flipped[f]) result.push_back(f);
  return result;
}

}  // namespace sdm
