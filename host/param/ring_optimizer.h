#pragma once
// One vertex's move in a planar chart of its one-ring, minimizing the untangling/distortion energy
// of its faces (Garanzha et al., "Foldover-free maps in 50 lines of code", 2021):
//   f(J) = ( |J|_F^2 + lambda (det J^2 + 1) ) / chi(det J, eps),  chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2
// where J maps the face's reference triangle onto its image in the chart. With eps > 0 the
// energy is finite for inverted faces, so tangled rings can be repaired; with keepValid, a move
// that would invert any face is refused, so a valid ring stays valid (the barrier case).
//
// The chart is the caller's: a tangent plane for a surface, the gnomonic chart for the sphere
// (in which a spherical triangle is positive exactly when its image is).
#include <glm/mat2x2.hpp>
#include <glm/vec2.hpp>

#include <functional>
#include <span>

namespace sdm {

/// A face around the moving vertex, in the chart. The face's corners in order are (q0, q1, q2)
/// with the moving vertex at corner `corner`; the other two corners' chart positions are given.
struct RingFace {
  glm::dvec2 corners[3];        // chart positions; corners[corner] is ignored (it is the vertex)
  int corner = 0;
  glm::dmat2 referenceInverse;  // inverse of the reference triangle's edge matrix
  double area = 1.0;            // reference area (the face's weight)
};

struct RingEnergy {
  double eps = 0.0;       // 0: pure barrier (every face must stay positive)
  double lambda = 1.0;    // weight of the area term
  bool keepValid = false; // refuse moves that make a positive face non-positive
};

/// An optional pull of the vertex toward a chart point (weight * |x - target|^2).
struct RingPull {
  glm::dvec2 target{0.0};
  double weight = 0.0;
};

struct RingMove {
  glm::dvec2 delta{0.0};  // chart offset of the accepted move
  bool moved = false;
};

/// Up to `newtonSteps` damped Newton steps from chart position x0; each step at most maxStep long.
RingMove optimizeRing(std::span<RingFace> faces, glm::dvec2 x0, const RingEnergy& energy, const RingPull& pull,
                      double maxStep, int newtonSteps);

/// Orientation (twice the signed area) of a ring face with the moving corner at x, and whether it
/// is positive with a margin relative to the face's size (an orientation rounding could flip is
/// not trusted).
double chartOrientation(const RingFace& face, const glm::dvec2& x);
bool clearlyPositiveInChart(const RingFace& face, const glm::dvec2& x);
/// The face's shape energy against its reference (conformal part only, a pure barrier).
double shapeEnergy(const RingFace& face, const glm::dvec2& x);

/// Energy of one face given its Jacobian.
double distortionEnergy(const glm::dmat2& j, double area, const RingEnergy& energy);

/// chi(D, eps) without cancellation.
double regularizedDet(double d, double eps);

}  // namespace sdm

namespace sdm {

/// Damped Newton steps over a vertex's two free coordinates when its energy is only available as
/// a function: `energy(delta, valid)` returns the energy with the vertex moved by delta and sets
/// `valid` to false where the move is not allowed. Derivatives by central differences of step h.
RingMove optimizeByDifferences(const std::function<double(const glm::dvec2&, bool&)>& energy, double h, double maxStep,
                               int newtonSteps);

/// Distortion energy of a 3D triangle against its reference, seen along `normal` (the target's
/// normal there): a face turned against the target has a negative determinant, which eps > 0
/// makes costly but finite, so such faces get repaired.
double targetFrameEnergy(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& normal,
                         const glm::dmat2& referenceInverse, double area, double lambda, double eps);

/// The energy a lifted face has in a fit through a sphere map: its shape (the conformal part,
/// |J|^2 / chi(det J)) from the chord triangle abc seen along `normal`, but its size from
/// `coveredArea`, the area of target surface the face really covers (a face spanning the tip of a
/// thin tail has a short chord yet covers the whole tip). area * (conformal + lambda (s^2+1)/s)
/// with s = coveredArea / area.
double liftedFaceEnergy(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& normal,
                        const glm::dmat2& referenceInverse, double area, double coveredArea, double lambda, double eps);

/// Distortion energy of a 3D triangle against its reference, measured in the triangle's own plane
/// (orientation does not enter: it is kept elsewhere); infinite for a triangle without area.
double ownPlaneEnergy(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dmat2& referenceInverse,
                      double area, double lambda);

}  // namespace sdm
