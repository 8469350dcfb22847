#include "param/reference_shapes.h"

#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>

#include <cmath>

namespace sdm {
namespace {

using glm::dmat2;
using glm::dvec2;
using glm::dvec3;

double det(const dmat2& m) { return m[0][0] * m[1][1] - m[1][0] * m[0][1]; }

// The triangle's edges in its own plane, first edge along x.
dmat2 planarEdges(const dvec3& a, const dvec3& b, const dvec3& c) {
  const dvec3 e1 = b - a, e2 = c - a;
  const dvec3 n = glm::cross(e1, e2);
  const double twice = glm::length(n), l1 = glm::length(e1);
  if (!(twice > 0.0) || !(l1 > 0.0)) return dmat2(0.0);
  const dvec3 u = e1 / l1, w = glm::cross(n / twice, u);
  return dmat2(dvec2(l1, 0.0), dvec2(glm::dot(e2, u), glm::dot(e2, w)));
}

}  // namespace

ReferenceShapes referenceShapes(std::span<const glm::vec3> rest, std::span<const glm::uvec3> triangles, double totalArea,
                                std::span<const double> areaFactor) {
  ReferenceShapes shapes;
  shapes.inverse.resize(triangles.size());
  shapes.area.resize(triangles.size());
  std::vector<dmat2> edges(triangles.size());
  double restArea = 0.0;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const glm::uvec3 t = triangles[f];
    edges[f] = planarEdges(dvec3(rest[t.x]), dvec3(rest[t.y]), dvec3(rest[t.z]));
    const double factor = areaFactor.empty() ? 1.0 : areaFactor[f];
    shapes.area[f] = 0.5 * det(edges[f]) * factor;
    restArea += shapes.area[f];
  }
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const double factor = areaFactor.empty() ? 1.0 : areaFactor[f];
    // Scale each reference triangle so that the total matches the target: det J ~ 1 on a fit
    // whose faces cover the target once.
    const double scale = std::sqrt(totalArea / restArea * factor);
    shapes.area[f] *= totalArea / restArea;
    shapes.inverse[f] = glm::inverse(scale * edges[f]);
  }
  return shapes;
}

}  // namespace sdm
