// Capped cylinder along z: staggered side rings (each ring turned half a segment from the one
// below, so side triangles are nearly equilateral) and cap discs made of concentric rings whose
// vertex counts shrink with the radius, so cap triangles keep the side's spacing instead of
// fanning from the centre.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "primitives/primitive_shapes.h"
#include "primitives/ring_strips.h"

namespace sdm {
namespace {

constexpr double kPi = std::numbers::pi;

struct CylinderLayout {
  int segments;  // vertices around the axis
  int rows;      // side bands between the two rims
  int capRings;  // rings on a cap, counting the rim, excluding the centre
};

CylinderLayout layout(const PrimitiveSpec& spec) {
  const double spacing = 2.0 * kPi * spec.radius / spec.segments;  // along the rim
  const double rowHeight = spacing * std::sqrt(3.0) / 2.0;         // equilateral rows
  CylinderLayout l;
  l.segments = spec.segments;
  l.rows = std::max(1, static_cast<int>(std::lround(spec.height / rowHeight)));
  l.capRings = std::max(1, static_cast<int>(std::lround(spec.radius / rowHeight)));
  return l;
}

int capRingCount(const CylinderLayout& l, int ring) {
  return std::max(3, static_cast<int>(std::lround(static_cast<double>(l.segments) * ring / l.capRings)));
}

}  // namespace

double cylinderVertexCount(const PrimitiveSpec& spec) {
  const CylinderLayout l = layout(spec);
  double count = double(l.rows + 1) * l.segments + 2.0;  // side rings and the two centres
  for (int ring = 1; ring < l.capRings; ++ring) count += 2.0 * capRingCount(l, ring);
  return count;
}

Mesh makeCylinder(const PrimitiveSpec& spec) {
  const CylinderLayout l = layout(spec);
  const glm::dvec3 center(spec.center);
  const double radius = spec.radius, halfHeight = 0.5 * spec.height;
  Mesh mesh;

  auto addVertex = [&](double x, double y, double z, const glm::dvec3& normal) {
    mesh.positions.emplace_back(center + glm::dvec3(x, y, z));
    mesh.normals.emplace_back(glm::normalize(normal));
    return static_cast<std::uint32_t>(mesh.positions.size() - 1);
  };
  auto addRing = [&](int count, double phase, double ringRadius, double z, double axialNormal,
                     double radialNormal) {
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (int j = 0; j < count; ++j) {
      const double angle = phase + 2.0 * kPi * j / count;
      const double c = std::cos(angle), s = std::sin(angle);
      addVertex(ringRadius * c, ringRadius * s, z, {radialNormal * c, radialNormal * s, axialNormal});
    }
    return evenRing(first, count, phase);
  };

  // Side rings, bottom rim first. The rims carry the normal halfway between side and cap.
  std::vector<VertexRing> side;
  for (int m = 0; m <= l.rows; ++m) {
    const double z = -halfHeight + spec.height * m / l.rows;
    const double axial = m == 0 ? -1.0 : (m == l.rows ? 1.0 : 0.0);
    side.push_back(addRing(l.segments, (m % 2) * kPi / l.segments, radius, z, axial, 1.0));
  }
  for (int m = 0; m < l.rows; ++m) stitchRings(side[m], side[m + 1], false, mesh.triangles);

  // Caps: rings from the rim inwards, then the centre.
  for (const int end : {0, 1}) {
    const double z = end ? halfHeight : -halfHeight;
    const double axial = end ? 1.0 : -1.0;
    VertexRing outer = end ? side.back() : side.front();
    for (int ring = l.capRings - 1; ring >= 1; --ring) {
      const int count = capRingCount(l, ring);
      VertexRing inner = addRing(count, (ring % 2) * kPi / count, radius * ring / l.capRings, z, axial, 0.0);
      stitchRings(outer, inner, !end, mesh.triangles);
      outer = std::move(inner);
    }
    VertexRing centre;
    centre.vertices.push_back(addVertex(0.0, 0.0, z, {0.0, 0.0, axial}));
    centre.angles.push_back(0.0);
    stitchRings(outer, centre, !end, mesh.triangles);
  }
  return mesh;
}

}  // namespace sdm
