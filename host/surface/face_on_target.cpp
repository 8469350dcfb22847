#include "surface/face_on_target.h"

#include <glm/geometric.hpp>

#include "geometry/triangle_geometry.h"

namespace sdm {

FaceOnTarget faceOnTarget(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const TargetSurface& target,
                          std::span<const std::uint32_t> cornerFaces) {
  FaceOnTarget out;
  const glm::dvec3 da(a), db(b), dc(c);
  if (isDegenerateTriangle(da, db, dc)) {
    out.side = FaceSide::Degenerate;
    return out;
  }
  out.areaVector = glm::cross(db - da, dc - da);
  out.closest = target.closestNear((a + b + c) / 3.0f, cornerFaces);
  if (!(glm::dot(out.areaVector, glm::dvec3(out.closest.normal)) > 0.0)) out.side = FaceSide::Flipped;
  return out;
}

}  // namespace sdm
