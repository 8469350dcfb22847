#include "param/ring_optimizer.h"

#include <glm/geometric.hpp>
#include <glm/gtx/norm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/tuning.h"

namespace sdm {
namespace {

using glm::dmat2;
using glm::dvec2;
using glm::dvec3;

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

// The face's Jacobian alone, for the line search, which needs no derivatives.
dmat2 jacobianOnly(const RingFace& face, const dvec2& x) {
  dvec2 q[3] = {face.corners[0], face.corners[1], face.corners[2]};
  q[face.corner] = x;
  return dmat2(q[1] - q[0], q[2] - q[0]) * face.referenceInverse;
}

FaceJacobian jacobianAt(const RingFace& face, const dvec2& x) {
  const dvec2 ex(1.0, 0.0), ey(0.0, 1.0);
  auto derivative = [&](const dvec2& axis) {
    if (face.corner == 0) return dmat2(-axis, -axis) * face.referenceInverse;
    if (face.corner == 1) return dmat2(axis, dvec2(0.0)) * face.referenceInverse;
    return dmat2(dvec2(0.0), axis) * face.referenceInverse;
  };
  return {jacobianOnly(face, x), derivative(ex), derivative(ey)};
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

double chartOrientation(const RingFace& face, const dvec2& x) {
  dvec2 q[3] = {face.corners[0], face.corners[1], face.corners[2]};
  q[face.corner] = x;
  const dvec2 e1 = q[1] - q[0], e2 = q[2] - q[0];
  return e1.x * e2.y - e1.y * e2.x;
}

bool clearlyPositiveInChart(const RingFace& face, const dvec2& x) {
  dvec2 q[3] = {face.corners[0], face.corners[1], face.corners[2]};
  q[face.corner] = x;
  const dvec2 e1 = q[1] - q[0], e2 = q[2] - q[0], e3 = q[2] - q[1];
  const double longest2 = std::max({glm::length2(e1), glm::length2(e2), glm::length2(e3)});
  return e1.x * e2.y - e1.y * e2.x > tuning::kPositiveHeightShare * longest2;
}

double shapeEnergy(const RingFace& face, const dvec2& x) {
  const dmat2 j = jacobianOnly(face, x);
  return det(j) > 0.0 ? distortionEnergy(j, face.area, RingEnergy{0.0, 0.0, true}) : 0.0;
}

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
  // A clearly positive face must stay so; one that starts nearly flat may only open (else a
  // flat face would lock every vertex around it forever).
  bool wasClear[128];
  const std::size_t tracked = std::min<std::size_t>(faces.size(), 128);
  for (std::size_t i = 0; i < tracked; ++i) wasClear[i] = clearlyPositiveInChart(faces[i], x0);
  // The energy at a trial position; `valid` false (and the energy unfinished) where the move would
  // close a face it must keep open.
  auto energyAt = [&](const dvec2& at, bool& valid) {
    double total = pull.weight * glm::length2(at - pull.target);
    valid = true;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const RingFace& face = faces[i];
      if (e.keepValid && !clearlyPositiveInChart(face, at)) {
        const double orientation = chartOrientation(face, at);
        const bool opening = i < tracked && !wasClear[i] && orientation > 0.0 && orientation >= chartOrientation(face, x0);
        if (!opening) {
          valid = false;
          return total;
        }
      }
      total += distortionEnergy(jacobianOnly(face, at), face.area, e);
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

RingMove optimizeByDifferences(const std::function<double(const dvec2&, bool&)>& energy, double h, double maxStep,
                               int newtonSteps) {
  RingMove move;
  dvec2 x(0.0);
  bool valid = true;
  double value = energy(x, valid);
  if (!valid || !std::isfinite(value)) return move;
  auto at = [&](double dx, double dy) {
    bool ok = true;
    const double e = energy(x + dvec2(dx, dy), ok);
    return ok ? e : std::numeric_limits<double>::infinity();
  };
  for (int step = 0; step < newtonSteps; ++step) {
    const double ex1 = at(h, 0), ex0 = at(-h, 0), ey1 = at(0, h), ey0 = at(0, -h), exy = at(h, h);
    if (!std::isfinite(ex1 + ex0 + ey1 + ey0 + exy)) break;  // too close to a limit to measure
    const dvec2 gradient((ex1 - ex0) / (2 * h), (ey1 - ey0) / (2 * h));
    const double hxx = (ex1 - 2 * value + ex0) / (h * h), hyy = (ey1 - 2 * value + ey0) / (h * h);
    const double hxy = (exy - ex1 - ey1 + value) / (h * h);
    const dvec2 direction = newtonDirection(gradient, dmat2(hxx, hxy, hxy, hyy));
    const double length = glm::length(direction);
    if (!(length > 0.0) || !std::isfinite(length)) break;
    double t = length > maxStep ? maxStep / length : 1.0;
    const double slope = glm::dot(gradient, direction);
    bool accepted = false;
    for (int tries = 0; tries < 20 && !accepted; ++tries, t *= 0.5) {
      bool ok = true;
      const dvec2 trial = x + t * direction;
      const double e = energy(trial, ok);
      if (ok && std::isfinite(e) && e <= value + 1e-4 * t * std::min(slope, 0.0)) {
        x = trial;
        value = e;
        accepted = true;
      }
    }
    if (!accepted) break;
    move.moved = true;
  }
  move.delta = x;
  return move;
}

double targetFrameEnergy(const dvec3& a, const dvec3& b, const dvec3& c, const dvec3& normal, const dmat2& referenceInverse,
                         double area, double lambda, double eps) {
  const dvec3 e1 = b - a, e2 = c - a;
  dvec3 t1 = e1 - glm::dot(e1, normal) * normal;
  double length = glm::length(t1);
  if (!(length > 1e-300)) {
    t1 = glm::cross(normal, std::fabs(normal.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0));
    length = glm::length(t1);
  }
  t1 /= length;
  const dvec3 t2 = glm::cross(normal, t1);
  const dmat2 p(dvec2(glm::dot(e1, t1), glm::dot(e1, t2)), dvec2(glm::dot(e2, t1), glm::dot(e2, t2)));
  return distortionEnergy(p * referenceInverse, area, RingEnergy{eps, lambda, false});
}

double liftedFaceEnergy(const dvec3& a, const dvec3& b, const dvec3& c, const dvec3& normal, const dmat2& referenceInverse,
                        double area, double coveredArea, double lambda, double eps) {
  const dvec3 e1 = b - a, e2 = c - a;
  dvec3 t1 = e1 - glm::dot(e1, normal) * normal;
  double length = glm::length(t1);
  if (!(length > 1e-300)) {
    t1 = glm::cross(normal, std::fabs(normal.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0));
    length = glm::length(t1);
  }
  t1 /= length;
  const dvec3 t2 = glm::cross(normal, t1);
  const dmat2 j = dmat2(dvec2(glm::dot(e1, t1), glm::dot(e1, t2)), dvec2(glm::dot(e2, t1), glm::dot(e2, t2))) * referenceInverse;
  const double conformal = inner(j, j) / regularizedDet(det(j), eps);
  const double size = std::max(coveredArea / area, 1e-300);
  return area * (conformal + lambda * (size * size + 1.0) / size);
}

double ownPlaneEnergy(const dvec3& a, const dvec3& b, const dvec3& c, const dmat2& referenceInverse, double area,
                      double lambda) {
  const dvec3 e1 = b - a, e2 = c - a;
  const dvec3 n = glm::cross(e1, e2);
  const double twice = glm::length(n), l1 = glm::length(e1);
  if (!(twice > 0.0) || !(l1 > 0.0)) return std::numeric_limits<double>::infinity();
  const dvec3 u = e1 / l1, w = glm::cross(n / twice, u);
  const dmat2 p(dvec2(l1, 0.0), dvec2(glm::dot(e2, u), glm::dot(e2, w)));
  return distortionEnergy(p * referenceInverse, area, RingEnergy{0.0, lambda, false});
}

}  // namespace sdm
