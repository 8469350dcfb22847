#include "fit/surface_untangler.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/stopwatch.h"
#include "geometry/triangle_geometry.h"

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

// chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2, without cancellation for negative D.
double chi(double d, double eps) {
  const double s = std::sqrt(eps * eps + d * d);
  return d >= 0.0 ? 0.5 * (d + s) : 0.5 * eps * eps / (s - d);
}

struct EnergyParameters {
  double eps, lambda;
};

double faceEnergy(const dmat2& j, double area, const EnergyParameters& e) {
  const double d = det(j);
  return area * (inner(j, j) + e.lambda * (d * d + 1.0)) / chi(d, e.eps);
}

// A tangent frame for a face whose target normal is n, aligned with its first edge.
struct Frame {
  dvec3 t1, t2;
};

Frame frameFor(const dvec3& n, const dvec3& edge) {
  dvec3 t1 = edge - glm::dot(edge, n) * n;
  double length = glm::length(t1);
  if (!(length > 1e-30)) {
    t1 = std::fabs(n.x) < 0.9 ? glm::cross(n, dvec3(1, 0, 0)) : glm::cross(n, dvec3(0, 1, 0));
    length = glm::length(t1);
  }
  t1 /= length;
  return {t1, glm::cross(n, t1)};
}

dvec2 toPlane(const Frame& f, const dvec3& v) { return {glm::dot(v, f.t1), glm::dot(v, f.t2)}; }

dvec3 faceNormal(const dvec3& na, const dvec3& nb, const dvec3& nc, const dvec3& geometric) {
  const dvec3 sum = na + nb + nc;
  const double length = glm::length(sum);
  return length > 1e-12 ? sum / length : geometric;
}

class Untangler {
 public:
  Untangler(const MeshTopology& topology, std::span<const glm::uvec3> triangles, const TargetSurface& target,
            const ReferenceShapes& reference, std::vector<glm::vec3>& positions, std::vector<std::uint32_t>& hints,
            const UntangleOptions& options)
      : topology_(topology), triangles_(triangles), target_(target), reference_(reference), x_(positions), hint_(hints),
        options_(options), normal_(positions.size()) {
    tbb::parallel_for(std::size_t(0), x_.size(), [&](std::size_t v) {
      const TargetPoint p = target_.project(x_[v], hint_[v]);
      x_[v] = p.point;
      hint_[v] = p.face;
      normal_[v] = p.normal;
    });
  }

  // The face's Jacobian in its current frame.
  dmat2 jacobian(std::uint32_t f) const {
    const glm::uvec3 t = triangles_[f];
    const dvec3 a(x_[t.x]), b(x_[t.y]), c(x_[t.z]);
    const dvec3 n = faceNormal(dvec3(normal_[t.x]), dvec3(normal_[t.y]), dvec3(normal_[t.z]),
                               dvec3(triangleNormal(x_[t.x], x_[t.y], x_[t.z])));
    const Frame frame = frameFor(n, b - a);
    const dmat2 p(toPlane(frame, b - a), toPlane(frame, c - a));
    return p * reference_.inverse[f];
  }

  struct Totals {
    double energy = 0.0, minDet = std::numeric_limits<double>::infinity();
    std::size_t inverted = 0;
  };

  Totals evaluate(const EnergyParameters& e) const {
    // Deterministic: the energy steers the step size, and a sum split as the threads happen to
    // steal work would differ in its last bits from run to run.
    return tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, triangles_.size(), 1024), Totals{},
        [&](const tbb::blocked_range<std::size_t>& range, Totals totals) {
          for (std::size_t f = range.begin(); f < range.end(); ++f) {
            const dmat2 j = jacobian(std::uint32_t(f));
            const double d = det(j);
            totals.energy += faceEnergy(j, reference_.area[f], e);
            totals.minDet = std::min(totals.minDet, d);
            totals.inverted += d <= 0.0;
          }
          return totals;
        },
        [](Totals a, const Totals& b) {
          a.energy += b.energy;
          a.minDet = std::min(a.minDet, b.minDet);
          a.inverted += b.inverted;
          return a;
        });
  }

  // Newton steps for one vertex in its tangent plane, then back onto the target.
  void optimizeVertex(std::uint32_t v, const EnergyParameters& e) {
    const auto faces = topology_.faces(v);
    struct Local {
      dmat2 j0, ja, jb;
      double area;
    };
    Local local[64];
    const std::size_t count = std::min<std::size_t>(faces.size(), 64);
    for (int step = 0; step < options_.newtonSteps; ++step) {
      const dvec3 n(normal_[v]);
      const Frame own = frameFor(n, dvec3(x_[topology_.ring(v)[0]]) - dvec3(x_[v]));
      double meanEdge = 0.0;
      for (std::uint32_t w : topology_.ring(v)) meanEdge += glm::length(dvec3(x_[w]) - dvec3(x_[v]));
      meanEdge /= double(topology_.ring(v).size());

      double energy = 0.0;
      dvec2 gradient(0.0);
      dmat2 hessian(0.0);
      for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t f = faces[i];
        const glm::uvec3 t = triangles_[f];
        const int corner = t.x == v ? 0 : (t.y == v ? 1 : 2);
        const dvec3 a(x_[t.x]), b(x_[t.y]), c(x_[t.z]);
        const dvec3 nf = faceNormal(dvec3(normal_[t.x]), dvec3(normal_[t.y]), dvec3(normal_[t.z]),
                                    dvec3(triangleNormal(x_[t.x], x_[t.y], x_[t.z])));
        const Frame frame = frameFor(nf, b - a);
        const dmat2& rinv = reference_.inverse[f];
        local[i].area = reference_.area[f];
        local[i].j0 = dmat2(toPlane(frame, b - a), toPlane(frame, c - a)) * rinv;
        // How the edge matrix changes when v moves by one unit along its own tangent axes.
        auto derivative = [&](const dvec3& axis) {
          const dvec2 d = toPlane(frame, axis);
          if (corner == 0) return dmat2(-d, -d) * rinv;
          if (corner == 1) return dmat2(d, dvec2(0.0)) * rinv;
          return dmat2(dvec2(0.0), d) * rinv;
        };
        local[i].ja = derivative(own.t1);
        local[i].jb = derivative(own.t2);
        accumulate(local[i].j0, local[i].ja, local[i].jb, local[i].area, e, energy, gradient, hessian);
      }
      const dvec2 direction = newtonDirection(gradient, hessian);
      double length = glm::length(direction);
      if (!(length > 0.0) || !std::isfinite(length)) return;
      const double limit = 0.5 * meanEdge;
      double stepSize = length > limit ? limit / length : 1.0;
      const double slope = glm::dot(gradient, direction);
      bool accepted = false;
      for (int tries = 0; tries < 24 && !accepted; ++tries, stepSize *= 0.5) {
        const dvec2 delta = stepSize * direction;
        double trial = 0.0;
        for (std::size_t i = 0; i < count; ++i)
          trial += faceEnergy(local[i].j0 + delta.x * local[i].ja + delta.y * local[i].jb, local[i].area, e);
        if (std::isfinite(trial) && trial <= energy + 1e-4 * stepSize * slope) {
          const dvec3 moved = dvec3(x_[v]) + delta.x * own.t1 + delta.y * own.t2;
          const TargetPoint p = target_.project(glm::vec3(moved), hint_[v]);
          x_[v] = p.point;
          hint_[v] = p.face;
          normal_[v] = p.normal;
          accepted = true;
        }
      }
      if (!accepted) return;
    }
  }

  static void accumulate(const dmat2& j0, const dmat2& ja, const dmat2& jb, double area, const EnergyParameters& e,
                         double& energy, dvec2& gradient, dmat2& hessian) {
    const double tr = inner(j0, j0);
    const dvec2 gTr = 2.0 * dvec2(inner(j0, ja), inner(j0, jb));
    const dmat2 hTr = 2.0 * dmat2(dvec2(inner(ja, ja), inner(ja, jb)), dvec2(inner(ja, jb), inner(jb, jb)));
    const double d = det(j0);
    const dmat2 c0 = cofactor(j0);
    const dvec2 gD(inner(c0, ja), inner(c0, jb));
    const double cross = inner(cofactor(ja), jb);
    const dmat2 hD(dvec2(2.0 * det(ja), cross), dvec2(cross, 2.0 * det(jb)));
    const double numerator = tr + e.lambda * (d * d + 1.0);
    const dvec2 gN = gTr + 2.0 * e.lambda * d * gD;
    const dmat2 hN = hTr + 2.0 * e.lambda * (glm::outerProduct(gD, gD) + d * hD);
    const double s = std::sqrt(e.eps * e.eps + d * d);
    const double x = chi(d, e.eps);
    const double x1 = x / s;                                   // chi'
    const double x2 = e.eps * e.eps / (2.0 * s * s * s);       // chi''
    const dvec2 gX = x1 * gD;
    const dmat2 hX = x2 * glm::outerProduct(gD, gD) + x1 * hD;
    energy += area * numerator / x;
    gradient += area * (gN / x - numerator * gX / (x * x));
    hessian += area * (hN / x - (glm::outerProduct(gN, gX) + glm::outerProduct(gX, gN)) / (x * x) +
                       2.0 * numerator * glm::outerProduct(gX, gX) / (x * x * x) - numerator * hX / (x * x));
  }

  // -H^-1 g with H made positive definite; the gradient direction if that fails.
  static dvec2 newtonDirection(const dvec2& g, const dmat2& h) {
    const double a = h[0][0], b = 0.5 * (h[0][1] + h[1][0]), c = h[1][1];
    const double mean = 0.5 * (a + c), radius = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
    const double low = mean - radius, high = mean + radius;
    const double shift = low < 1e-9 * std::fabs(high) ? 1e-6 * std::fabs(high) - low + 1e-300 : 0.0;
    const double a2 = a + shift, c2 = c + shift;
    const double determinant = a2 * c2 - b * b;
    if (!(determinant > 0.0) || !std::isfinite(determinant)) return -g;
    return -dvec2((c2 * g.x - b * g.y) / determinant, (a2 * g.y - b * g.x) / determinant);
  }

  void sweep(const std::vector<std::vector<std::uint32_t>>& colours, std::span<const std::uint8_t> fixed,
             const EnergyParameters& e) {
    for (const auto& colour : colours) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, colour.size(), 32), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i < r.end(); ++i)
          if (fixed.empty() || !fixed[colour[i]]) optimizeVertex(colour[i], e);
      });
    }
  }

  UntangleResult run(std::span<const std::uint8_t> fixed, ProgressSink& progress) {
    const auto started = std::chrono::steady_clock::now();
    const auto colours = colourVertices(topology_);
    EnergyParameters e{1e-9, options_.areaWeight};
    Totals totals = evaluate(e);
    UntangleResult result;
    result.invertedBefore = totals.inverted;
    // Garanzha et al.'s continuation: eps large enough that every face counts while tangled,
    // shrinking as the energy settles.
    e.eps = totals.minDet > 0.0 ? 1e-9 : std::sqrt(1e-8 + 0.04 * totals.minDet * totals.minDet);
    totals = evaluate(e);
    // Outer iterations: sweeps at a fixed eps until the energy settles, then the eps update.
    int relaxed = 0;
    while (result.sweeps < options_.maxSweeps + options_.relaxSweeps) {
      const double outerStart = totals.energy;
      Totals next = totals;
      for (int inner = 0; inner < options_.sweepsPerEpsilon; ++inner) {
        const double before = next.energy;
        sweep(colours, fixed, e);
        next = evaluate(e);
        ++result.sweeps;
        progress.step("untangling", std::min(1.0, double(result.sweeps) / double(options_.maxSweeps)));
        if (next.inverted == 0) ++relaxed;
        if (before - next.energy < 1e-4 * before) break;
      }
      const double sigma = std::max(outerStart > 0.0 ? 1.0 - next.energy / outerStart : 0.0, 0.1);
      const double mu = (1.0 - sigma) * chi(next.minDet, e.eps);
      e.eps = next.minDet < mu ? 2.0 * std::sqrt(mu * (mu - next.minDet)) : 1e-9;
      totals = evaluate(e);
      if (totals.inverted == 0 && relaxed >= options_.relaxSweeps) break;
      if (totals.inverted > 0 && result.sweeps >= options_.maxSweeps) break;
    }
    result.invertedAfter = totals.inverted;
    result.minDetAfter = totals.minDet;
    result.energy = totals.energy;
    result.epsilon = e.eps;
    result.seconds = secondsSince(started);
    return result;
  }

 private:
  const MeshTopology& topology_;
  std::span<const glm::uvec3> triangles_;
  const TargetSurface& target_;
  const ReferenceShapes& reference_;
  std::vector<glm::vec3>& x_;
  std::vector<std::uint32_t>& hint_;
  const UntangleOptions& options_;
  std::vector<glm::vec3> normal_;
};

}  // namespace

UntangleResult untangleOnSurface(const MeshTopology& topology, std::span<const glm::uvec3> triangles,
                                 const TargetSurface& target, const ReferenceShapes& reference,
                                 std::span<const std::uint8_t> fixed, std::vector<glm::vec3>& positions,
                                 std::vector<std::uint32_t>& hints, const UntangleOptions& options, ProgressSink& progress) {
  Untangler untangler(topology, triangles, target, reference, positions, hints, options);
  return untangler.run(fixed, progress);
}

}  // namespace sdm
