#pragma once
// Numbers to colours: a perceptual colour map for distances, two colours for anchor vs free.
#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace sdm {

/// Matplotlib's viridis at t in [0, 1] (clamped): dark blue-violet to yellow, lightness rising
/// evenly, so equal steps in distance look like equal steps in colour, in print and for
/// colour-blind readers.
glm::vec3 viridis(float t);

/// The scale an error picture uses when none is given: the largest distance (never zero, so that
/// a perfect fit still gets a valid colour bar).
float defaultErrorScale(std::span<const float> distances);

/// Each distance mapped through viridis on [0, scale]; larger distances saturate at the top colour.
std::vector<glm::vec3> errorColours(std::span<const float> distances, float scale);

/// Vertices within `anchorDistance` of the target are anchors (palette::kAnchor), the rest free
/// (palette::kFree). `anchors`, when given, receives how many are anchors.
std::vector<glm::vec3> labelColours(std::span<const float> distances, float anchorDistance, std::size_t* anchors = nullptr);

}  // namespace sdm
