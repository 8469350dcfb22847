#pragma once
// Reference triangles: the shape each face should keep in a map (the template's own triangles,
// scaled to the area the map covers), as the inverse edge matrices the distortion energy uses.
#include <span>
#include <vector>

#include <glm/mat2x2.hpp>
#include <glm/vec3.hpp>

namespace sdm {

/// Per face: the inverse of its reference edge matrix (2D) and its reference area.
struct ReferenceShapes {
  std::vector<glm::dmat2> inverse;
  std::vector<double> area;
};

/// The rest triangles, scaled so their total area equals `totalArea`; `areaFactor` (optional, one
/// per face) scales individual faces' reference areas (density control).
ReferenceShapes referenceShapes(std::span<const glm::vec3> rest, std::span<const glm::uvec3> triangles, double totalArea,
                                std::span<const double> areaFactor = {});

}  // namespace sdm
