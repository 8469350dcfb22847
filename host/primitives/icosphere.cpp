// Sphere and ellipsoid: a subdivided icosahedron. Every subdivision splits each triangle into four
// and pushes the new edge midpoints back onto the unit sphere, so level L has 10*4^L+2 vertices
// and nearly equilateral faces. Unit directions are kept in double between levels so that the
// final float positions sit on the radius to float precision.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <stdexcept>

#include "primitives/primitive_shapes.h"

namespace sdm {
namespace {

struct UnitSphereMesh {
  std::vector<glm::dvec3> directions;
  std::vector<glm::uvec3> triangles;
};

UnitSphereMesh icosahedron() {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  UnitSphereMesh mesh;
  mesh.directions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                     {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (glm::dvec3& d : mesh.directions) d = glm::normalize(d);
  // Counter-clockwise seen from outside.
  mesh.triangles = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  return mesh;
}

// Edge midpoints keyed by their lower endpoint: no vertex of a subdivided icosahedron has more than
// six neighbours, so six slots per vertex replace a hash map (and keep the numbering deterministic).
class MidpointTable {
 public:
  explicit MidpointTable(std::size_t vertexCount) : slots_(vertexCount) {}

  std::uint32_t midpoint(std::uint32_t a, std::uint32_t b, std::vector<glm::dvec3>& directions) {
    const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
    for (Slot& slot : slots_[lo]) {
      if (slot.other == hi) return slot.midpoint;
      if (slot.other == kEmpty) {
        slot.other = hi;
        slot.midpoint = static_cast<std::uint32_t>(directions.size());
        directions.push_back(glm::normalize(directions[lo] + directions[hi]));
        return slot.midpoint;
      }
    }
    throw std::logic_error("icosphere: vertex with more than six neighbours");
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffffu;
  struct Slot {
    std::uint32_t other = kEmpty;
    std::uint32_t midpoint = 0;
  };
  std::vector<std::array<Slot, 6>> slots_;
};

void subdivide(UnitSphereMesh& mesh) {
  const std::size_t faceCount = mesh.triangles.size();
  MidpointTable table(mesh.directions.size());
  mesh.directions.reserve(mesh.directions.size() + faceCount * 3 / 2);
  std::vector<glm::uvec3> finer;
  finer.reserve(faceCount * 4);
  for (const glm::uvec3& t : mesh.triangles) {
    const std::uint32_t ab = table.midpoint(t.x, t.y, mesh.directions);
    const std::uint32_t bc = table.midpoint(t.y, t.z, mesh.directions);
    const std::uint32_t ca = table.midpoint(t.z, t.x, mesh.directions);
    finer.push_back({t.x, ab, ca});
    finer.push_back({t.y, bc, ab});
    finer.push_back({t.z, ca, bc});
    finer.push_back({ab, bc, ca});
  }
  mesh.triangles = std::move(finer);
}

UnitSphereMesh unitIcosphere(int level) {
  UnitSphereMesh mesh = icosahedron();
  for (int i = 0; i < level; ++i) subdivide(mesh);
  return mesh;
}

}  // namespace

Mesh makeIcosphere(const PrimitiveSpec& spec) {
  const UnitSphereMesh unit = unitIcosphere(spec.level);
  const glm::dvec3 center(spec.center);
  const double radius = spec.radius;
  Mesh mesh;
  mesh.positions.reserve(unit.directions.size());
  mesh.normals.reserve(unit.directions.size());
  for (const glm::dvec3& d : unit.directions) {
    mesh.positions.emplace_back(center + radius * d);
    mesh.normals.emplace_back(d);
  }
  mesh.triangles = unit.triangles;
  return mesh;
}

Mesh makeEllipsoid(const PrimitiveSpec& spec) {
  const UnitSphereMesh unit = unitIcosphere(spec.level);
  const glm::dvec3 center(spec.center), radii(spec.radii);
  Mesh mesh;
  mesh.positions.reserve(unit.directions.size());
  mesh.normals.reserve(unit.directions.size());
  for (const glm::dvec3& d : unit.directions) {
    mesh.positions.emplace_back(center + radii * d);
    // The gradient of |x/radii|^2 at x = radii*d is 2*d/radii.
    mesh.normals.emplace_back(glm::normalize(d / radii));
  }
  mesh.triangles = unit.triangles;
  return mesh;
}

}  // namespace sdm
