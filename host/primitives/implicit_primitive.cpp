// Humanoid and quadruped templates: blended capsules, polygonized by marching tetrahedra on a grid
// `resolution` cells across the height, then remeshed on the implicit surface.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>

#include "core/errors.h"
#include "primitives/implicit_shapes.h"
#include "primitives/marching_tetrahedra.h"
#include "primitives/primitive_shapes.h"
#include "primitives/surface_remesher.h"

namespace sdm {
namespace {

ScalarGrid sampleGrid(const BlendedCapsules& shape, double spacing) {
  // Two cells of margin keep the outermost samples positive, so the polygonization is closed.
  ScalarGrid grid;
  grid.spacing = spacing;
  grid.origin = shape.boundsMin() - 2.0 * spacing;
  const glm::dvec3 extent = shape.boundsMax() - shape.boundsMin();
  for (int a = 0; a < 3; ++a) grid.samples[a] = static_cast<int>(std::ceil(extent[a] / spacing)) + 5;
  grid.values.resize(static_cast<std::size_t>(grid.samples.x) * grid.samples.y * grid.samples.z);
  // Every sample is independent, so slices can be filled in parallel without changing a bit.
  tbb::parallel_for(0, grid.samples.z, [&](int k) {
    glm::dvec3 gradient;
    for (int j = 0; j < grid.samples.y; ++j)
      for (int i = 0; i < grid.samples.x; ++i)
        grid.at(i, j, k) = shape.evaluate(grid.origin + spacing * glm::dvec3(i, j, k), gradient);
  });
  return grid;
}

// Keeps the component with the most faces. A coarse grid can leave a crumb of a thin part
// disconnected; the template is meant to be one piece.
void keepLargestComponent(PolygonMesh& mesh) {
  std::vector<std::uint32_t> parent(mesh.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const glm::uvec3& t : mesh.triangles) {
    parent[find(t.x)] = find(t.y);
    parent[find(t.y)] = find(t.z);
  }
  std::vector<std::uint32_t> faceCount(mesh.positions.size(), 0);
  for (const glm::uvec3& t : mesh.triangles) ++faceCount[find(t.x)];
  const auto largest =
      static_cast<std::uint32_t>(std::max_element(faceCount.begin(), faceCount.end()) - faceCount.begin());
  std::vector<std::uint32_t> renumber(mesh.positions.size(), 0xffffffffu);
  PolygonMesh kept;
  for (const glm::uvec3& t : mesh.triangles) {
    if (find(t.x) != largest) continue;
    glm::uvec3 out;
    for (int k = 0; k < 3; ++k) {
      if (renumber[t[k]] == 0xffffffffu) {
        renumber[t[k]] = static_cast<std::uint32_t>(kept.positions.size());
        kept.positions.push_back(mesh.positions[t[k]]);
      }
      out[k] = renumber[t[k]];
    }
    kept.triangles.push_back(out);
  }
  mesh = std::move(kept);
}

// Beyond this many samples (8 bytes each) the grid would not fit comfortably in memory.
constexpr double kMaxGridSamples = 64e6;

Mesh polygonizeTemplate(const BlendedCapsules& shape, double spacing, const PrimitiveSpec& spec) {
  const glm::dvec3 cells = (shape.boundsMax() - shape.boundsMin()) / spacing + 5.0;
  if (cells.x * cells.y * cells.z > kMaxGridSamples)
    throw InputError(describePrimitiveSpec(spec) +
                     ": the sampling grid would be too large; lower the resolution" +
                     (spec.kind == "quadruped" ? " or make the size more even" : ""));
  PolygonMesh polygons = marchingTetrahedra(sampleGrid(shape, spacing));
  keepLargestComponent(polygons);
  RemeshOptions options;
  options.targetEdgeLength = 0.75 * spacing;
  remeshOntoImplicit(polygons, shape, options);

  Mesh mesh;
  mesh.positions.reserve(polygons.positions.size());
  mesh.normals.reserve(polygons.positions.size());
  glm::dvec3 gradient;
  for (const glm::dvec3& p : polygons.positions) {
    mesh.positions.emplace_back(p);
    shape.evaluate(p, gradient);
    mesh.normals.emplace_back(glm::normalize(gradient));
  }
  mesh.triangles = std::move(polygons.triangles);

  // Every step above keeps the genus; a grid too coarse to separate two limbs is the one way to
  // lose it, and the resolution limits are chosen so that it does not happen.
  const long long vertices = static_cast<long long>(mesh.positions.size());
  const long long faces = static_cast<long long>(mesh.triangles.size());
  if (vertices - faces / 2 != 2)  // closed triangle mesh: E = 3F/2, so V - E + F = V - F/2
    throw InputError(describePrimitiveSpec(spec) +
                     ": the grid is too coarse for this shape; raise the resolution");
  return mesh;
}

}  // namespace

Mesh makeHumanoid(const PrimitiveSpec& spec) {
  const double height = spec.height;
  const BlendedCapsules shape(humanoidParts(), glm::dvec3(height), glm::dvec3(spec.center));
  return polygonizeTemplate(shape, height / spec.resolution, spec);
}

Mesh makeQuadruped(const PrimitiveSpec& spec) {
  const BlendedCapsules shape(quadrupedParts(), glm::dvec3(spec.size), glm::dvec3(spec.center));
  // Cells across the height of the unscaled design, at the scale of the most squeezed axis: a
  // non-uniform size must not make legs thinner than the cells that sample them.
  const double designHeight = (shape.boundsMax().z - shape.boundsMin().z) / spec.size.z;
  const double finestScale = std::min({spec.size.x, spec.size.y, spec.size.z});
  return polygonizeTemplate(shape, designHeight * finestScale / spec.resolution, spec);
}

}  // namespace sdm
