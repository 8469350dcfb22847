#include "primitives/ellipsoid_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace sdm {
namespace {

constexpr int kMaxBisections = 1100;  // more than enough to exhaust double precision on [s0, s1]

double robustLength(double a, double b) {
  const double m = std::max(std::abs(a), std::abs(b));
  if (m == 0.0) return 0.0;
  return m * std::sqrt((a / m) * (a / m) + (b / m) * (b / m));
}
double robustLength(double a, double b, double c) {
  const double m = std::max({std::abs(a), std::abs(b), std::abs(c)});
  if (m == 0.0) return 0.0;
  return m * std::sqrt((a / m) * (a / m) + (b / m) * (b / m) + (c / m) * (c / m));
}

// Root of (r0 z0 / (s + r0))^2 + (z1 / (s + 1))^2 = 1 for the ellipse case.
double rootOfEllipse(double r0, double z0, double z1, double g) {
  const double n0 = r0 * z0;
  double s0 = z1 - 1.0, s1 = g < 0.0 ? 0.0 : robustLength(n0, z1) - 1.0, s = 0.0;
  for (int i = 0; i < kMaxBisections; ++i) {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1) break;
    const double ratio0 = n0 / (s + r0), ratio1 = z1 / (s + 1.0);
    g = ratio0 * ratio0 + ratio1 * ratio1 - 1.0;
    if (g > 0.0)
      s0 = s;
    else if (g < 0.0)
      s1 = s;
    else
      break;
  }
  return s;
}

double rootOfEllipsoid(double r0, double r1, double z0, double z1, double z2, double g) {
  const double n0 = r0 * z0, n1 = r1 * z1;
  double s0 = z2 - 1.0, s1 = g < 0.0 ? 0.0 : robustLength(n0, n1, z2) - 1.0, s = 0.0;
  for (int i = 0; i < kMaxBisections; ++i) {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1) break;
    const double ratio0 = n0 / (s + r0), ratio1 = n1 / (s + r1), ratio2 = z2 / (s + 1.0);
    g = ratio0 * ratio0 + ratio1 * ratio1 + ratio2 * ratio2 - 1.0;
    if (g > 0.0)
      s0 = s;
    else if (g < 0.0)
      s1 = s;
    else
      break;
  }
  return s;
}

// e0 >= e1 > 0, y0, y1 >= 0.
void closestOnEllipse(double e0, double e1, double y0, double y1, double& x0, double& x1) {
  if (y1 > 0.0) {
    if (y0 > 0.0) {
      const double z0 = y0 / e0, z1 = y1 / e1, g = z0 * z0 + z1 * z1 - 1.0;
      if (g != 0.0) {
        const double r0 = (e0 / e1) * (e0 / e1);
        const double s = rootOfEllipse(r0, z0, z1, g);
        x0 = r0 * y0 / (s + r0);
        x1 = y1 / (s + 1.0);
      } else {
        x0 = y0;
        x1 = y1;
      }
    } else {
      x0 = 0.0;
      x1 = e1;
    }
  } else {
    const double numerator = e0 * y0, denominator = e0 * e0 - e1 * e1;
    if (numerator < denominator) {
      const double xde0 = numerator / denominator;
      x0 = e0 * xde0;
      x1 = e1 * std::sqrt(std::max(0.0, 1.0 - xde0 * xde0));
    } else {
      x0 = e0;
      x1 = 0.0;
    }
  }
}

// e0 >= e1 >= e2 > 0, y0, y1, y2 >= 0.
void closestOnSortedEllipsoid(const std::array<double, 3>& e, const std::array<double, 3>& y,
                              std::array<double, 3>& x) {
  if (y[2] > 0.0) {
    if (y[1] > 0.0) {
      if (y[0] > 0.0) {
        const double z0 = y[0] / e[0], z1 = y[1] / e[1], z2 = y[2] / e[2];
        const double g = z0 * z0 + z1 * z1 + z2 * z2 - 1.0;
        if (g != 0.0) {
          const double r0 = (e[0] / e[2]) * (e[0] / e[2]), r1 = (e[1] / e[2]) * (e[1] / e[2]);
          const double s = rootOfEllipsoid(r0, r1, z0, z1, z2, g);
          x = {r0 * y[0] / (s + r0), r1 * y[1] / (s + r1), y[2] / (s + 1.0)};
        } else {
          x = y;
        }
      } else {
        x[0] = 0.0;
        closestOnEllipse(e[1], e[2], y[1], y[2], x[1], x[2]);
      }
    } else {
      x[1] = 0.0;
      if (y[0] > 0.0) {
        closestOnEllipse(e[0], e[2], y[0], y[2], x[0], x[2]);
      } else {
        x[0] = 0.0;
        x[2] = e[2];
      }
    }
  } else {
    // On the plane of the two longer axes: the closest point may still leave the plane when the
    // query is inside, near the centre.
    const double denominator0 = e[0] * e[0] - e[2] * e[2], denominator1 = e[1] * e[1] - e[2] * e[2];
    const double numerator0 = e[0] * y[0], numerator1 = e[1] * y[1];
    if (numerator0 < denominator0 && numerator1 < denominator1) {
      const double xde0 = numerator0 / denominator0, xde1 = numerator1 / denominator1;
      const double discriminant = 1.0 - xde0 * xde0 - xde1 * xde1;
      if (discriminant > 0.0) {
        x = {e[0] * xde0, e[1] * xde1, e[2] * std::sqrt(discriminant)};
        return;
      }
    }
    x[2] = 0.0;
    closestOnEllipse(e[0], e[1], y[0], y[1], x[0], x[1]);
  }
}

}  // namespace

glm::dvec3 closestPointOnEllipsoid(const glm::dvec3& semiAxes, const glm::dvec3& query) {
  // Sort the axes longest first (stable, so equal axes keep their order) and fold the query into
  // the first octant; undo both at the end.
  std::array<int, 3> order = {0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return semiAxes[i] > semiAxes[j]; });
  std::array<double, 3> e{}, y{}, x{};
  for (int k = 0; k < 3; ++k) {
    e[k] = semiAxes[order[k]];
    y[k] = std::abs(query[order[k]]);
  }
  closestOnSortedEllipsoid(e, y, x);
  glm::dvec3 result;
  for (int k = 0; k < 3; ++k) result[order[k]] = std::copysign(x[k], query[order[k]]);
  return result;
}

}  // namespace sdm
