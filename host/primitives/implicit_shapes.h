#pragma once
// Smooth organic shapes as implicit functions: capsules joined by a smooth union. The humanoid
// and quadruped templates are built this way and then polygonized (marching_tetrahedra.h) and
// cleaned up (surface_remesher.h).
#include <glm/vec3.hpp>
#include <vector>

namespace sdm {

/// A scalar field whose zero set is a closed surface: negative inside, positive outside, close to
/// a signed distance near the surface.
class ImplicitFunction {
 public:
  virtual ~ImplicitFunction() = default;
  /// The value at p; `gradient` receives its gradient (not necessarily unit length).
  virtual double evaluate(const glm::dvec3& p, glm::dvec3& gradient) const = 0;
};

struct CapsulePart {
  glm::dvec3 a, b;  // segment end points (equal for a ball)
  double radius;
  double blendRadius;  // how far the crease where it joins the parts before it is rounded
};

/// Smooth union of capsules (each blended into the union of the ones before it) in a design frame, mapped to
/// the world by a per-axis scale about the design's bounding-box centre, which lands on `center`.
class BlendedCapsules final : public ImplicitFunction {
 public:
  BlendedCapsules(std::vector<CapsulePart> parts, const glm::dvec3& scale, const glm::dvec3& center);

  double evaluate(const glm::dvec3& p, glm::dvec3& gradient) const override;

  /// World-space bounds of the union of the capsules (the blend only fills concave creases).
  glm::dvec3 boundsMin() const { return boundsMin_; }
  glm::dvec3 boundsMax() const { return boundsMax_; }

 private:
  std::vector<CapsulePart> parts_;
  glm::dvec3 scale_, center_, designCenter_;
  double distanceScale_;  // keeps values close to world distances under the per-axis scale
  glm::dvec3 boundsMin_, boundsMax_;
};

/// "Cylinderman": head, neck, torso, two arms held away from the body, two legs apart. Unit
/// height in the design frame (z up, x to the side, y front to back).
std::vector<CapsulePart> humanoidParts();

/// "Animal": body along x, four legs, neck and head at +x, tail at -x. The body (without head
/// and tail) is one unit long in the design frame; z up.
std::vector<CapsulePart> quadrupedParts();

}  // namespace sdm
