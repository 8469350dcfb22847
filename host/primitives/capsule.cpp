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
namespace {

constexpr double kPi = std::numbers::pi;

struct CapsuleLayout {
  double bandLength;  // the straight part
  double rows;        // bands of the straight part (0: one equator ring), a whole number
  int latitudes;      // rings of a hemisphere, counting the equator, excluding the pole
};

CapsuleLayout layout(const PrimitiveSpec& spec) {
  const double radius = spec.radius;
  const double rowHeight = 2.0 * kPi * radius / spec.segments * std::sqrt(3.0) / 2.0;
  CapsuleLayout l;
  l.bandLength = std::max(0.0, static_cast<double>(spec.height) - 2.0 * radius);
  // Kept in double: a long thin capsule's count of rows exceeds an int before the vertex cap refuses it.
  l.rows = std::round(l.bandLength / rowHeight);
  l.latitudes = std::max(1, static_cast<int>(std::lround(0.5 * kPi * radius / rowHeight)));
  return l;
}

int latitudeRingCount(int segments, int k, int latitudes) {
  return std::max(3, static_cast<int>(std::lround(segments * std::cos(0.5 * kPi * k / latitudes))));
}

}  // namespace

double capsuleVertexCount(const PrimitiveSpec& spec) {
  const CapsuleLayout l = layout(spec);
  double count = (l.rows == 0.0 ? 1.0 : l.rows + 1.0) * spec.segments + 2.0;  // band rings and the poles
  for (int k = 1; k < l.latitudes; ++k) count += 2.0 * latitudeRingCount(spec.segments, k, l.latitudes);
  return count;
}

Mesh makeCapsule(const PrimitiveSpec& spec) {
  const int segments = spec.segments;
  const double radius = spec.radius;
  const CapsuleLayout l = layout(spec);
  const double bandLength = l.bandLength;
  // Zero rows: one equator at z = 0, which still lies on the (short) band.
  const int rows = static_cast<int>(l.rows);
  const int latitudes = l.latitudes;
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
      const int count = latitudeRingCount(segments, k, latitudes);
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
