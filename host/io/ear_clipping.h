#pragma once
// Triangulating a simple polygon that is not convex: ear clipping in the polygon's own plane.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace sdm {

/// The corners of `polygon` (indices into `positions`) in the polygon's plane: projected along its
/// Newell normal, counter-clockwise, into `projected`. False when the polygon has no area (all
/// corners on one line or one point).
bool projectOntoPolygonPlane(std::span<const std::uint32_t> polygon, std::span<const glm::vec3> positions,
                             std::vector<glm::dvec2>& projected);

/// True when the projected polygon turns left (or goes straight) at every corner and winds once.
bool isConvexPolygon(std::span<const glm::dvec2> corners);

/// n - 2 triangles (indices into `corners`, each in the polygon's cyclic corner order) that tile
/// the counter-clockwise simple polygon `corners`, appended to `triangles`: repeatedly cuts off a
/// corner whose triangle turns left and holds no other corner. False, with `triangles` as it was,
/// when the polygon crosses itself and no such corner is left. O(n x reflex corners).
bool clipEars(std::span<const glm::dvec2> corners, std::vector<glm::uvec3>& triangles);

}  // namespace sdm
