// Exact closest-point queries for the primitives that have a closed form. Everything is computed
// in double relative to the centre, and the result is rounded to float once, so a returned point
// lies on the surface to float precision.
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "primitives/ellipsoid_distance.h"
#include "primitives/primitive_shapes.h"
#include "primitives/primitives.h"

namespace sdm {
namespace {

// Shapes implement the double-precision query relative to their centre; the base class does the
// float conversion and the offset.
class CenteredSurface : public AnalyticSurface {
 public:
  explicit CenteredSurface(const glm::vec3& center) : center_(center) {}

  SurfacePoint closestPoint(const glm::vec3& query) const final {
    glm::dvec3 normal;
    const glm::dvec3 local = closestLocal(glm::dvec3(query) - center_, normal);
    return {glm::vec3(center_ + local), glm::vec3(glm::normalize(normal))};
  }
  float signedDistance(const glm::vec3& query) const final {
    return static_cast<float>(signedDistanceLocal(glm::dvec3(query) - center_));
  }

 protected:
  virtual glm::dvec3 closestLocal(const glm::dvec3& q, glm::dvec3& normal) const = 0;
  virtual double signedDistanceLocal(const glm::dvec3& q) const = 0;

 private:
  glm::dvec3 center_;
};

// A unit direction for q, or `fallback` when q is the zero vector.
glm::dvec3 directionOr(const glm::dvec3& q, const glm::dvec3& fallback) {
  const double length = glm::length(q);
  return length > 0.0 ? q / length : fallback;
}

class SphereSurface final : public CenteredSurface {
 public:
  SphereSurface(const glm::vec3& center, double radius) : CenteredSurface(center), radius_(radius) {}

 protected:
  glm::dvec3 closestLocal(const glm::dvec3& q, glm::dvec3& normal) const override {
    normal = directionOr(q, {0.0, 0.0, 1.0});  // from the centre every direction is closest
    return radius_ * normal;
  }
  double signedDistanceLocal(const glm::dvec3& q) const override { return glm::length(q) - radius_; }

 private:
  double radius_;
};

class EllipsoidSurface final : public CenteredSurface {
 public:
  EllipsoidSurface(const glm::vec3& center, const glm::dvec3& radii)
      : CenteredSurface(center), radii_(radii) {}

 protected:
  glm::dvec3 closestLocal(const glm::dvec3& q, glm::dvec3& normal) const override {
    const glm::dvec3 x = closestPointOnEllipsoid(radii_, q);
    normal = directionOr(x / (radii_ * radii_), {0.0, 0.0, 1.0});
    return x;
  }
  double signedDistanceLocal(const glm::dvec3& q) const override {
    const glm::dvec3 x = closestPointOnEllipsoid(radii_, q);
    const glm::dvec3 scaled = q / radii_;
    const double distance = glm::distance(q, x);
    return glm::dot(scaled, scaled) < 1.0 ? -distance : distance;
  }

 private:
  glm::dvec3 radii_;
};

// Capped cylinder along z: side, two caps, and the two rim circles where they meet.
class CylinderSurface final : public CenteredSurface {
 public:
  CylinderSurface(const glm::vec3& center, double radius, double height)
      : CenteredSurface(center), radius_(radius), halfHeight_(0.5 * height) {}

 protected:
  glm::dvec3 closestLocal(const glm::dvec3& q, glm::dvec3& normal) const override {
    const double rho = std::hypot(q.x, q.y);
    const glm::dvec3 radial = rho > 0.0 ? glm::dvec3(q.x / rho, q.y / rho, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
    const double capZ = q.z >= 0.0 ? halfHeight_ : -halfHeight_;
    const double outsideSide = rho - radius_, outsideCap = std::abs(q.z) - halfHeight_;
    glm::dvec3 p;
    if (outsideSide > 0.0 && outsideCap > 0.0) {  // nearest the rim
      p = radius_ * radial + glm::dvec3(0.0, 0.0, capZ);
      normal = directionOr(q - p, radial);
    } else if (outsideSide > 0.0 || (outsideCap <= 0.0 && -outsideSide <= -outsideCap)) {  // the side
      p = glm::dvec3(radius_ * radial.x, radius_ * radial.y, q.z);
      normal = radial;
    } else {  // a cap
      p = glm::dvec3(q.x, q.y, capZ);
      normal = glm::dvec3(0.0, 0.0, q.z >= 0.0 ? 1.0 : -1.0);
    }
    return p;
  }
  double signedDistanceLocal(const glm::dvec3& q) const override {
    const double side = std::hypot(q.x, q.y) - radius_, cap = std::abs(q.z) - halfHeight_;
    if (side > 0.0 || cap > 0.0) return std::hypot(std::max(side, 0.0), std::max(cap, 0.0));
    return std::max(side, cap);
  }

 private:
  double radius_, halfHeight_;
};

// Capsule along z: all points at `radius` from the segment between the hemisphere centres.
class CapsuleSurface final : public CenteredSurface {
 public:
  CapsuleSurface(const glm::vec3& center, double radius, double height)
      : CenteredSurface(center), radius_(radius), halfBand_(std::max(0.0, 0.5 * height - radius)) {}

 protected:
  glm::dvec3 closestLocal(const glm::dvec3& q, glm::dvec3& normal) const override {
    const glm::dvec3 axisPoint(0.0, 0.0, std::clamp(q.z, -halfBand_, halfBand_));
    normal = directionOr(q - axisPoint, {1.0, 0.0, 0.0});
    return axisPoint + radius_ * normal;
  }
  double signedDistanceLocal(const glm::dvec3& q) const override {
    return glm::distance(q, glm::dvec3(0.0, 0.0, std::clamp(q.z, -halfBand_, halfBand_))) - radius_;
  }

 private:
  double radius_, halfBand_;
};

class BoxSurface final : public CenteredSurface {
 public:
  BoxSurface(const glm::vec3& center, const glm::dvec3& size) : CenteredSurface(center), half_(0.5 * size) {}

 protected:
  glm::dvec3 closestLocal(const glm::dvec3& q, glm::dvec3& normal) const override {
    const glm::dvec3 clamped = glm::clamp(q, -half_, half_);
    if (clamped != q) {  // outside: the clamped point is the closest
      normal = glm::normalize(q - clamped);
      return clamped;
    }
    // Inside (or on the surface): the nearest face, lowest axis first on ties.
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (half_[a] - std::abs(q[a]) < half_[axis] - std::abs(q[axis])) axis = a;
    glm::dvec3 p = q;
    const double side = q[axis] >= 0.0 ? 1.0 : -1.0;
    p[axis] = side * half_[axis];
    normal = glm::dvec3(0.0);
    normal[axis] = side;
    return p;
  }
  double signedDistanceLocal(const glm::dvec3& q) const override {
    const glm::dvec3 outside = glm::abs(q) - half_;
    const double inside = std::min(std::max({outside.x, outside.y, outside.z}), 0.0);
    return glm::length(glm::max(outside, 0.0)) + inside;
  }

 private:
  glm::dvec3 half_;
};

}  // namespace

std::unique_ptr<AnalyticSurface> makeAnalyticSurface(const PrimitiveSpec& spec) {
  validatePrimitiveSpec(spec, describePrimitiveSpec(spec));
  if (spec.kind == "sphere") return std::make_unique<SphereSurface>(spec.center, spec.radius);
  if (spec.kind == "ellipsoid")
    return std::make_unique<EllipsoidSurface>(spec.center, glm::dvec3(spec.radii));
  if (spec.kind == "cylinder")
    return std::make_unique<CylinderSurface>(spec.center, spec.radius, spec.height);
  if (spec.kind == "capsule") return std::make_unique<CapsuleSurface>(spec.center, spec.radius, spec.height);
  if (spec.kind == "box") return std::make_unique<BoxSurface>(spec.center, glm::dvec3(spec.size));
  return nullptr;  // humanoid, quadruped: no closed form
}

}  // namespace sdm
