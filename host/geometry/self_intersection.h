#pragma once
// Self-intersections of a triangle mesh: pairs of faces that share no vertex and yet meet.
// Faces that share a vertex always meet there, so they are never reported, even when they fold
// onto each other (the flipped-face count sees those).
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "geometry/triangle_scene.h"

namespace sdm {

using FacePair = std::pair<std::uint32_t, std::uint32_t>;

/// Every unordered pair (f, g), f < g, of faces of `scene` that share no vertex index and whose
/// closed triangles intersect (touching counts), in ascending order. Candidates come from the
/// scene's hierarchy (each face's bounding ball), the test is trianglesIntersect(); parallel.
std::vector<FacePair> findSelfIntersections(const TriangleScene& scene);

/// The same, only the pairs with at least one face among `faces` (which need not be sorted).
std::vector<FacePair> findSelfIntersections(const TriangleScene& scene, std::span<const std::uint32_t> faces);

}  // namespace sdm
