#include "primitives/implicit_shapes.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace sdm {
namespace {

// Signed distance to a capsule and its unit gradient.
double capsuleDistance(const CapsulePart& part, const glm::dvec3& p, glm::dvec3& gradient) {
  const glm::dvec3 ab = part.b - part.a;
  const double lengthSquared = glm::dot(ab, ab);
  const double t = lengthSquared > 0.0 ? std::clamp(glm::dot(p - part.a, ab) / lengthSquared, 0.0, 1.0) : 0.0;
  const glm::dvec3 offset = p - (part.a + t * ab);
  const double length = glm::length(offset);
  gradient = length > 0.0 ? offset / length : glm::dvec3(0.0, 0.0, 1.0);
  return length - part.radius;
}

}  // namespace

BlendedCapsules::BlendedCapsules(std::vector<CapsulePart> parts, const glm::dvec3& scale,
                                 const glm::dvec3& center)
    : parts_(std::move(parts)), scale_(scale), center_(center) {
  glm::dvec3 lo(parts_.front().a), hi(parts_.front().a);
  for (const CapsulePart& part : parts_) {
    lo = glm::min(lo, glm::min(part.a, part.b) - part.radius);
    hi = glm::max(hi, glm::max(part.a, part.b) + part.radius);
  }
  designCenter_ = 0.5 * (lo + hi);
  distanceScale_ = std::min({scale_.x, scale_.y, scale_.z});
  boundsMin_ = center_ + scale_ * (lo - designCenter_);
  boundsMax_ = center_ + scale_ * (hi - designCenter_);
}

// Polynomial smooth minimum (quadratic, as in Quilez's smin), folded over the parts. Where two
// values differ by less than the blend radius the result dips below both, rounding the crease;
// elsewhere it is the plain minimum, so limbs further apart than the blend radius stay apart.
double BlendedCapsules::evaluate(const glm::dvec3& world, glm::dvec3& gradient) const {
  const glm::dvec3 p = (world - center_) / scale_ + designCenter_;
  glm::dvec3 partGradient;
  double value = capsuleDistance(parts_.front(), p, gradient);
  for (std::size_t i = 1; i < parts_.size(); ++i) {
    const double k = parts_[i].blendRadius;
    const double d = capsuleDistance(parts_[i], p, partGradient);
    const double h = std::max(k - std::abs(value - d), 0.0) / k;
    // d(smin)/d(smaller) = 1 - h/2, d(smin)/d(larger) = h/2.
    const double wSmaller = 1.0 - 0.5 * h, wLarger = 0.5 * h;
    if (value <= d) {
      gradient = wSmaller * gradient + wLarger * partGradient;
      value = value - 0.25 * h * h * k;
    } else {
      gradient = wLarger * gradient + wSmaller * partGradient;
      value = d - 0.25 * h * h * k;
    }
  }
  // Chain rule through the per-axis scale.
  gradient = gradient / scale_ * distanceScale_;
  return value * distanceScale_;
}

std::vector<CapsulePart> humanoidParts() {
  // Design frame: feet at z = 0, top of the head at z = 1. Arms blend with a wider radius: the
  // armpit is the narrowest crease of the shape and must stay resolvable on a coarse grid.
  std::vector<CapsulePart> parts = {
      {{0.0, 0.0, 0.50}, {0.0, 0.0, 0.64}, 0.12, 0.0},      // torso
      {{0.0, 0.0, 0.74}, {0.0, 0.0, 0.80}, 0.045, 0.03},    // neck
      {{0.0, 0.0, 0.895}, {0.0, 0.0, 0.895}, 0.105, 0.03},  // head
  };
  for (const double side : {-1.0, 1.0}) {
    parts.push_back({{side * 0.10, 0.0, 0.68}, {side * 0.36, 0.0, 0.42}, 0.04, 0.06});   // arm, held out
    parts.push_back({{side * 0.085, 0.0, 0.45}, {side * 0.12, 0.0, 0.05}, 0.05, 0.04});  // leg
  }
  return parts;
}

std::vector<CapsulePart> quadrupedParts() {
  // Design frame: body from x = -0.5 to 0.5, feet at z = -0.605.
  std::vector<CapsulePart> parts = {
      {{-0.32, 0.0, 0.0}, {0.32, 0.0, 0.0}, 0.18, 0.0},      // body
      {{0.35, 0.0, 0.05}, {0.52, 0.0, 0.32}, 0.075, 0.05},   // neck
      {{0.52, 0.0, 0.36}, {0.68, 0.0, 0.30}, 0.085, 0.04},   // head and snout
      {{-0.45, 0.0, 0.05}, {-0.64, 0.0, 0.17}, 0.05, 0.04},  // tail
  };
  for (const double front : {-1.0, 1.0})
    for (const double side : {-1.0, 1.0})
      parts.push_back(
          {{front * 0.30, side * 0.10, -0.05}, {front * 0.32, side * 0.13, -0.55}, 0.055, 0.05});  // leg
  return parts;
}

}  // namespace sdm
