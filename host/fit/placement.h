#pragma once
// Where the template starts and where a primitive target sits (docs/fitting.md).
//
//  - Template around a target (the paper's assumption 2: the initial SDM covers the target): the
//    template is moved to the target's bounding-box centre and scaled uniformly until, seen from
//    that centre, its surface lies beyond every control point by a 10 % margin (Embree rays).
//  - A primitive target for a mesh template (mesh -> primitive, part B.5): the primitive is
//    centred on the template's surface centroid, aligned with its principal axes and sized
//    *inside* it (a fraction of the template's mean radius), so that every template vertex starts
//    on the outer side of the control points and can win.
#include <glm/mat3x3.hpp>

#include <memory>
#include <span>
#include <vector>

#include "core/tuning.h"
#include "primitives/primitives.h"

namespace sdm {

/// p -> translation + scale * rotation * p.
struct Similarity {
  glm::mat3 rotation{1.0f};
  float scale = 1.0f;
  glm::vec3 translation{0.0f};
  glm::vec3 apply(const glm::vec3& p) const { return translation + scale * (rotation * p); }
  glm::vec3 applyToNormal(const glm::vec3& n) const { return rotation * n; }
};

/// The similarity that makes `templatePositions` enclose `targetPoints` (see above).
Similarity encloseTarget(std::span<const glm::vec3> templatePositions, std::span<const glm::uvec3> templateTriangles,
                         std::span<const glm::vec3> targetPoints, float margin = tuning::kEnclosingMargin);

/// A primitive placed in space: its canonical shape (spec, centred at the origin) and a similarity.
struct PlacedPrimitive {
  PrimitiveSpec spec;
  Similarity placement;
};

/// Sizes and places `spec` inside the template (see above); `fraction` of the template's size.
PlacedPrimitive placePrimitiveInside(const PrimitiveSpec& spec, std::span<const glm::vec3> templatePositions,
                                     std::span<const glm::uvec3> templateTriangles, float fraction);

/// The primitive's mesh after placement.
Mesh placedPrimitiveMesh(const PlacedPrimitive& primitive);

/// The primitive's exact surface after placement (null for shapes without a closed form).
std::unique_ptr<AnalyticSurface> placedPrimitiveSurface(const PlacedPrimitive& primitive);

}  // namespace sdm
