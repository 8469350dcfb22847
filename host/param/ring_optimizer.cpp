#include "param/ring_optimizer.h"

#include <glm/geometric.hpp>
#include <glm/gtx/norm.hpp>

#include <cmath>
#include <limits>

namespace sdm {
namespace {

using glm::dmat2;
using glm::dvec2;

double inner(const dmat2& a, const dmat2& b) {
  return a[0][0] * b[0][0] + a[0][1] * b[0][1] + a[1][0] * b[1][0] + a[1][1] * b[1][1];
}
double det(const dmat2& m) { return m[0][0] * m[1][1] - m[1][0] * m[0][1]; }
// d det(J) = <cofactor(J), dJ>.
dmat2 cofactor(const dmat2& m) { return dmat2(dvec2(m[1][1], -m[1][0]), dvec2(-m[0][1], m[0][0])); }

// The face's Jacobian with the moving vertex at x, and its derivatives along the chart axes.
struct FaceJacobian {
  dmat2 j, ja, jb;
};

FaceJacobian jacobianAt(const RingFace& face, const dvec2& x) {
  dvec2 q[3] = {face.corners[0], face.corners[1], face.corners[2]};
  q[face.corner] = x;
  const dmat2 p(q[1] - q[0], q[2] - q[0]);
  const dvec2 ex(1.0, 0.0), ey(0.0, 1.0);
  auto derivative = [&](const dvec2& axis) {
    if (face.corner == 0) return dmat2(-axis, -axis) * face.referenceInverse;
    if (face.corner == 1) return dmat2(axis, dvec2(0.0)) * face.referenceInverse;
    return dmat2(dvec2(0.0), axis) * face.referenceInverse;
  };
  return {p * face.referenceInverse, derivative(ex), derivative(ey)};
}

// Value, gradient and Hessian of one face's energy in the chart coordinates of the vertex.
void accumulate(const FaceJacobian& f, double area, const RingEnergy& e, double& value, dvec2& gradient, dmat2& hessian) {
  const double tr = inner(f.j, f.j);
  const dvec2 gTr = 2.0 * dvec2(inner(f.j, f.ja), inner(f.j, f.jb));
  const dmat2 hTr = 2.0 * dmat2(dvec2(inner(f.ja, f.ja), inner(f.ja, f.jb)), dvec2(inner(f.ja, f.jb), inner(f.jb, f.jb)));
  const double d = det(f.j);
  const dmat2 c0 = cofactor(f.j);
  const dvec2 gD(inner(c0, f.ja), inner(c0, f.jb));
  const double mixed = inner(cofactor(f.ja), f.jb);
  const dmat2 hD(dvec2(2.0 * det(f.ja), mixed), dvec2(mixed, 2.0 * det(f.jb)));
  const double n = tr + e.lambda * (d * d + 1.0);
  const dvec2 gN = gTr + 2.0 * e.lambda * d * gD;
  const dmat2 hN = hTr + 2.0 * e.lambda * (glm::outerProduct(gD, gD) + d * hD);
  const double s = std::sqrt(e.eps * e.eps + d * d);
  const double x = regularizedDet(d, e.eps);
  const double x1 = s > 0.0 ? x / s : 0.5;                        // chi'
  const double x2 = s > 0.0 ? e.eps * e.eps / (2.0 * s * s * s) : 0.0;  // chi''
  const dvec2 gX = x1 * gD;
  const dmat2 hX = x2 * glm::outerProduct(gD, gD) + x1 * hD;
  value += area * n / x;
  gradient += area * (gN / x - n * gX / (x * x));
  hessian += area * (hN / x - (glm::outerProduct(gN, gX) + glm::outerProduct(gX, gN)) / (x * x) +
                     2.0 * n * glm::outerProduct(gX, gX) / (x * x * x) - n * hX / (x * x));
}

// -H^-1 g with H shifted to be positive definite.
dvec2 newtonDirection(const dvec2& g, const dmat2& h) {
  const double a = h[0][0], b = 0.5 * (h[0][1] + h[1][0]), c = h[1][1];
  const double mean = 0.5 * (a + c), radius = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  const double low = mean - radius, high = mean + radius;
  const double floor = 1e-8 * std::max(std::fabs(high), 1e-300);
  const double shift = low < floor ? floor - low : 0.0;
  const double a2 = a + shift, c2 = c + shift;
  const double determinant = a2 * c2 - b * b;
  if (!(determinant > 0.0) || !std::isfinite(determinant)) return -g;
  return -dvec2((c2 * g.x - b * g.y) / determinant, (a2 * g.y - b * g.x) / determinant);
}

}  // namespace

double regularizedDet(double d, double eps) {
  const double s = std::sqrt(eps * eps + d * d);
  return d >= 0.0 ? 0.5 * (d + s) : 0.5 * eps * eps / (s - d);
}

double distortionEnergy(const dmat2& j, double area, const RingEnergy& e) {
  const double d = det(j);
  if (e.eps <= 0.0 && !(d > 0.0)) return std::numeric_limits<double>::infinity();
  return area * (inner(j, j) + e.lambda * (d * d + 1.0)) / regularizedDet(d, e.eps);
}

RingMove optimizeRing(std::span<RingFace> faces, dvec2 x0, const RingEnergy& e, const RingPull& pull, double maxStep,
                      int newtonSteps) {
  RingMove move;
  dvec2 x = x0;
  auto energyAt = [&](const dvec2& at, bool& valid) {
    double total = pull.weight * glm::length2(at - pull.target);
    valid = true;
    for (const RingFace& face : faces) {
      const FaceJacobian f = jacobianAt(face, at);
      if (e.keepValid && !(det(f.j) > 0.0)) valid = false;
      total += distortionEnergy(f.j, face.area, e);
    }
    return total;
  };
  for (int step = 0; step < newtonSteps; ++step) {
    double value = pull.weight * glm::length2(x - pull.target);
    dvec2 gradient = 2.0 * pull.weight * (x - pull.target);
    dmat2 hessian(2.0 * pull.weight, 0.0, 0.0, 2.0 * pull.weight);
    for (const RingFace& face : faces) accumulate(jacobianAt(face, x), face.area, e, value, gradient, hessian);
    if (!std::isfinite(value)) return move;
    const dvec2 direction = newtonDirection(gradient, hessian);
    const double length = glm::length(direction);
    if (!(length > 0.0) || !std::isfinite(length)) break;
    double t = length > maxStep ? maxStep / length : 1.0;
    const double slope = glm::dot(gradient, direction);
    bool accepted = false;
    for (int tries = 0; tries < 30 && !accepted; ++tries, t *= 0.5) {
      const dvec2 trial = x + t * direction;
      bool valid = true;
      const double energy = energyAt(trial, valid);
      if (valid && std::isfinite(energy) && energy <= value + 1e-4 * t * std::min(slope, 0.0)) {
        x = trial;
        accepted = true;
      }
    }
    if (!accepted) break;
    move.moved = true;
  }
  move.delta = x - x0;
  return move;
}

}  // namespace sdm

namespace sdm {

RingMove optimizeMappedRing(std::span<RingFace> energyFaces, std::span<RingFace> validityFaces,
                            const MappedVertex& mapping, const RingEnergy& e, const RingPull& pull, double maxStep,
                            int newtonSteps) {
  RingMove move;
  dvec2 delta(0.0);
  dvec2 x = mapping.position(delta);
  auto valid = [&](const dvec2& d) {
    for (const RingFace& face : validityFaces)
      if (!(det(jacobianAt(face, d).j) > 0.0)) return false;
    return true;
  };
  auto energyAt = [&](const dvec2& d, const dvec2& at) {
    double total = pull.weight * glm::length2(d - pull.target);
    for (const RingFace& face : energyFaces) total += distortionEnergy(jacobianAt(face, at).j, face.area, e);
    return total;
  };
  for (int step = 0; step < newtonSteps; ++step) {
    double value = 0.0;
    dvec2 gx(0.0);
    dmat2 hx(0.0);
    for (const RingFace& face : energyFaces) accumulate(jacobianAt(face, x), face.area, e, value, gx, hx);
    // Chain rule through the mapping (linearized at the current delta).
    const dmat2& a = mapping.jacobian;
    dvec2 gradient = glm::transpose(a) * gx + 2.0 * pull.weight * (delta - pull.target);
    dmat2 hessian = glm::transpose(a) * hx * a + dmat2(2.0 * pull.weight, 0.0, 0.0, 2.0 * pull.weight);
    value += pull.weight * glm::length2(delta - pull.target);
    if (!std::isfinite(value)) break;
    const dvec2 direction = newtonDirection(gradient, hessian);
    const double length = glm::length(direction);
    if (!(length > 0.0) || !std::isfinite(length)) break;
    double t = length > maxStep ? maxStep / length : 1.0;
    const double slope = glm::dot(gradient, direction);
    bool accepted = false;
    for (int tries = 0; tries < 24 && !accepted; ++tries, t *= 0.5) {
      const dvec2 trial = delta + t * direction;
      if (e.keepValid && !valid(trial)) continue;
      const dvec2 at = mapping.position(trial);
      const double energy = energyAt(trial, at);
      if (std::isfinite(energy) && energy <= value + 1e-4 * t * std::min(slope, 0.0)) {
        delta = trial;
        x = at;
        accepted = true;
      }
    }
    if (!accepted) break;
    move.moved = true;
  }
  move.delta = delta;
  return move;
}

}  // namespace sdm
