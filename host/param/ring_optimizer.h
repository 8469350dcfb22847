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

/// Energy of one face given its Jacobian.
double distortionEnergy(const glm::dmat2& j, double area, const RingEnergy& energy);

/// chi(D, eps) without cancellation.
double regularizedDet(double d, double eps);

}  // namespace sdm

namespace sdm {

/// A vertex whose free coordinates (delta, in one chart) are not the chart its energy is measured
/// in: moving it by delta puts it at position(delta) in the energy chart (e.g. a vertex that moves
/// on the sphere but is measured on the surface the sphere maps to). `jacobian` is d position /
/// d delta at delta = 0 (for the Newton step); `position` is exact (for the line search).
struct MappedVertex {
  glm::dmat2 jacobian{1.0};
  std::function<glm::dvec2(const glm::dvec2&)> position;
};

/// Like optimizeRing, but over delta: the energy of `energyFaces` (moving corner at
/// position(delta)) plus the pull, while every face of `validityFaces` (moving corner at delta)
/// must stay positive.
RingMove optimizeMappedRing(std::span<RingFace> energyFaces, std::span<RingFace> validityFaces,
                            const MappedVertex& mapping, const RingEnergy& energy, const RingPull& pull, double maxStep,
                            int newtonSteps);

}  // namespace sdm
