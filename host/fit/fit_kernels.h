#pragma once
// The arithmetic of each backend job for one element, shared by the CPU backend and mirrored
// line by line in shaders/ (the GPU twin). Plain float math in a fixed order, so both backends
// agree to rounding.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <span>

#include "fit/fit_backend.h"

namespace sdm::kernels {

/// SD(v, p) = n_p . (v - p) (eq. 6).
inline float signedDistance(const glm::vec3& v, const glm::vec3& p, const glm::vec3& n) { return glm::dot(n, v - p); }

/// H(p, f): distance from p to the plane of triangle abc (to a, if the triangle has no area).
inline float planeDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float length = std::sqrt(glm::dot(n, n));
  if (!(length > 0.0f)) return glm::length(p - a);
  return std::fabs(glm::dot(p - a, n)) / length;
}

/// Eq. 17 for one touched vertex of a batch (see NeighbourhoodBatch for the rule).
inline glm::vec3 neighbourhoodMove(const NeighbourhoodBatch& batch, std::size_t touched, std::span<const glm::vec3> snapshot) {
  const std::uint32_t v = batch.vertices[touched];
  const glm::vec3 position = snapshot[v];
  glm::vec3 pull(0.0f), keep(0.0f);
  float total = 0.0f;
  for (std::uint32_t e = batch.start[touched]; e < batch.start[touched + 1]; ++e) {
    const std::uint32_t k = batch.selection[e];
    const float g = batch.weight[e];
    pull += g * (batch.targets[k] - position);
    keep += g * (position - snapshot[batch.winners[k]]);
    total += g;
  }
  const float scale = 1.0f / std::max(1.0f, total);
  if (batch.anchored[touched]) return position + pull * scale;
  return position + (pull + batch.alpha * keep) * scale;
}

}  // namespace sdm::kernels
