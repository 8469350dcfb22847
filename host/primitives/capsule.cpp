// Capsule along z: a staggered cylinder band between two hemispheres. Hemisphere latitude rings
// keep the equator's spacing by shrinking their vertex count with cos(latitude), so faces stay
// well shaped right up to the poles.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "primitives/primitive_shapes.h"
#include "primitives/ring_strips.h"

namespace sdm {

Mesh makeCapsule(const PrimitiveSpec& spec) {
  constexpr double kPi = std::numbers::pi;
  const int segments = spec.segments;
  const double radius = spec.radius;
  const double bandLength = std::max(0.0, static_cast<double>(spec.height) - 2.0 * radius);
  const double rowHeight = 2.0 * kPi * radius / segments * std::sqrt(3.0) / 2.0;
  // Zero rows: one equator at z = 0, which still lies on the (short) band.
  const int rows = static_cast<int>(std::lround(bandLength / rowHeight));
  const int latitudes = std::max(1, static_cast<int>(std::lround(0.5 * kPi * radius / rowHeight)));
  const glm::dvec3 center(spec.center);
  Mesh mesh;

  auto addVertex = [&](const glm::dvec3& p, const glm::dvec3& normal) {
    mesh.positions.emplace_back(center + p);
    mesh.normals.emplace_back(glm::normalize(normal));
    return static_cast<std::uint32_t>(mesh.positions.size() - 1);
  };
  // A ring at latitude `lat` (0 = equator) of the hemisphere centred at height zCentre.
  auto addRing = [&](int count, double phase, double lat, double zCentre, double side) {
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (int j = 0; j < count; ++j) {
      const double angle = phase + 2.0 * kPi * j / count;
      const glm::dvec3 normal(std::cos(lat) * std::cos(angle), std::cos(lat) * std::sin(angle),
                              side * std::sin(lat));
      addVertex(glm::dvec3(0.0, 0.0, zCentre) + radius * normal, normal);
    }
    return evenRing(first, count, phase);
  };

  std::vector<VertexRing> band;
  if (rows == 0) {
    band.push_back(addRing(segments, 0.0, 0.0, 0.0, 1.0));
  } else {
    for (int m = 0; m <= rows; ++m)
      band.push_back(
          addRing(segments, (m % 2) * kPi / segments, 0.0, -0.5 * bandLength + bandLength * m / rows, 1.0));
  }
  for (int m = 0; m < rows; ++m) stitchRings(band[m], band[m + 1], false, mesh.triangles);

  for (const int end : {0, 1}) {
    const double side = end ? 1.0 : -1.0;
    const double zCentre = side * 0.5 * bandLength;
    VertexRing lower = end ? band.back() : band.front();
    for (int k = 1; k < latitudes; ++k) {
      const double lat = 0.5 * kPi * k / latitudes;
      const int count = std::max(3, static_cast<int>(std::lround(segments * std::cos(lat))));
      VertexRing upper = addRing(count, (k % 2) * kPi / count, lat, zCentre, side);
      stitchRings(lower, upper, !end, mesh.triangles);
      lower = std::move(upper);
    }
    VertexRing pole;
    pole.vertices.push_back(addVertex({0.0, 0.0, zCentre + side * radius}, {0.0, 0.0, side}));
    pole.angles.push_back(0.0);
    stitchRings(lower, pole, !end, mesh.triangles);
  }
  return mesh;
}

}  // namespace sdm
