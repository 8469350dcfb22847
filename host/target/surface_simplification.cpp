#include "target/surface_simplification.h"

#include <meshoptimizer.h>

namespace sdm {
namespace {

// Relative error (of the mesh's extent) the simplifier may reach to get down to the asked count:
// large, because the count is what is asked; the fit is later measured against the full data.
constexpr float kSimplificationMaxRelativeError = 0.05f;

}  // namespace

TriangleSoup simplifySurface(const TriangleSoup& surface, std::size_t triangles) {
  std::vector<unsigned> indices;
  indices.reserve(surface.triangles.size() * 3);
  for (const glm::uvec3& t : surface.triangles) indices.insert(indices.end(), {t.x, t.y, t.z});
  std::vector<unsigned> kept(indices.size());
  float reached = 0.0f;
  kept.resize(meshopt_simplify(kept.data(), indices.data(), indices.size(), &surface.positions[0].x,
                               surface.positions.size(), sizeof(glm::vec3), triangles * 3,
                               kSimplificationMaxRelativeError, 0, &reached));
  TriangleSoup result;
  std::vector<unsigned> remap(surface.positions.size(), ~0u);
  for (std::size_t i = 0; i + 2 < kept.size(); i += 3) {
    glm::uvec3 t;
    for (int k = 0; k < 3; ++k) {
      unsigned& r = remap[kept[i + std::size_t(k)]];
      if (r == ~0u) r = unsigned(result.positions.size()), result.positions.push_back(surface.positions[kept[i + std::size_t(k)]]);
      t[k] = r;
    }
    result.triangles.push_back(t);
  }
  return result;
}

}  // namespace sdm
