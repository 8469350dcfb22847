#pragma once
// The rotation that best lays one set of directions over another, pair by pair (Kabsch, via an SVD).
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <span>

namespace sdm {

/// The proper rotation R maximizing sum w_i (R a_i) . b_i; `w` empty means all 1. The vectors are
/// taken as given: centre them first to fit point sets.
glm::dmat3 bestRotation(std::span<const glm::dvec3> a, std::span<const glm::dvec3> b, std::span<const double> w = {});

}  // namespace sdm
