#pragma once
// A cloud seen from one side only, as an aerial scan sees terrain and roofs: one height over each
// point of a ground plane. Its normals cannot be oriented as one sheet (walls are sampled too
// sparsely to join the roofs to the ground), and a wrap of it is either in pieces or too coarse.
// It is closed as a slab instead: the points' own triangulation over the plane on top, skirts down
// its border and a flat bottom below the lowest point.
#include <optional>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "target/triangle_soup.h"

namespace sdm {

struct HeightField {
  glm::dvec3 up{0.0, 0.0, 1.0};  // the thinnest axis of the points (unit)
  glm::dvec3 across[2]{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};  // the ground plane's axes: across[0] x across[1] = up
  double alongUpShare = 0.0;     // share of the points whose normal is near `up`
};

/// The height-field reading of the points: `up` is the axis of least spread, turned to the side of
/// the file's +z (or +y, when it is nearer y), and alongUpShare the share of the (unoriented)
/// normals within tuning::kHeightFieldNormalCosine of it.
HeightField heightFieldOf(std::span<const glm::vec3> points, std::span<const glm::vec3> normals);

/// The closed slab over the points (height_field.h's header says how), outward; every point
/// that the ground plane does not see twice is one of its vertices. Empty when the points span no
/// area over the plane.
/// `field` is heightFieldOf(points, ...).
TriangleSoup heightFieldSlab(std::span<const glm::vec3> points, const HeightField& field, double depth);

/// Per triangle of `slab` (heightFieldSlab's, `depth` as given to it): 1 where it lies on the
/// scan, 0 where the slab made it. The skirts and the bottom are made; so is a top triangle with an
/// edge longer than `longestDataEdge`: it bridges a gap in the scan (most often a wall, which an
/// aerial scanner sees edge-on), and a fit over it has no data under it.
std::vector<std::uint8_t> heightFieldDataLabels(const TriangleSoup& slab, const HeightField& field, double depth,
                                                double longestDataEdge);

}  // namespace sdm
