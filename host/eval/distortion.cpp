#include "eval/distortion.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "surface/face_orientation.h"

namespace sdm {
namespace {

using Triangle = std::array<glm::dvec3, 3>;

Triangle corners(std::span<const glm::vec3> positions, const glm::uvec3& t) {
  return {glm::dvec3(positions[t.x]), glm::dvec3(positions[t.y]), glm::dvec3(positions[t.z])};
}

double area(const Triangle& t) { return 0.5 * glm::length(glm::cross(t[1] - t[0], t[2] - t[0])); }

double cornerAngle(const Triangle& t, int k) {
  const glm::dvec3 u = t[(k + 1) % 3] - t[k], v = t[(k + 2) % 3] - t[k];
  return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}

// The edge vectors b - a and c - a in a frame of the triangle's own plane: x along b - a, y
// towards c, so both triangles of a pair are laid out with the same (counter-clockwise) winding
// and the map between them has a positive determinant.
struct PlanarEdges {
  glm::dvec2 e1, e2;
};

PlanarEdges planarEdges(const Triangle& t) {
  const glm::dvec3 u = t[1] - t[0], v = t[2] - t[0];
  const glm::dvec3 x = glm::normalize(u);
  const glm::dvec3 y = glm::normalize(glm::cross(glm::cross(u, v), x));
  return {{glm::length(u), 0.0}, {glm::dot(v, x), glm::dot(v, y)}};
}

// sigma1 / sigma2 of J = O S^-1 (columns: edges), closed form for 2x2 (Q +- R).
double conformalRatio(const PlanarEdges& source, const PlanarEdges& output) {
  // S = [e1 e2] is upper triangular (e1.y = 0), so its inverse is explicit.
  const double s11 = source.e1.x, s12 = source.e2.x, s22 = source.e2.y;
  const double i11 = 1.0 / s11, i12 = -s12 / (s11 * s22), i22 = 1.0 / s22;
  const double j11 = output.e1.x * i11, j12 = output.e1.x * i12 + output.e2.x * i22;
  const double j21 = output.e1.y * i11, j22 = output.e1.y * i12 + output.e2.y * i22;
  const double e = 0.5 * (j11 + j22), f = 0.5 * (j11 - j22), g = 0.5 * (j21 + j12), h = 0.5 * (j21 - j12);
  const double q = std::hypot(e, h), r = std::hypot(f, g);
  const double sigma1 = q + r, sigma2 = std::fabs(q - r);
  return sigma2 > 0.0 ? std::max(1.0, sigma1 / sigma2) : std::numeric_limits<double>::infinity();
}

struct FaceDistortion {
  bool measured = false;
  double weight = 0, angle = 0, areaLog = 0, conformal = 1;
};

}  // namespace

Distortion measureDistortion(std::span<const glm::vec3> source, std::span<const glm::vec3> output,
                             std::span<const glm::uvec3> triangles) {
  double sourceTotal = 0.0, outputTotal = 0.0;
  for (const glm::uvec3& t : triangles) sourceTotal += area(corners(source, t)), outputTotal += area(corners(output, t));

  std::vector<FaceDistortion> faces(triangles.size());
  tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t f) {
    const glm::uvec3 t = triangles[f];
    if (t.x == t.y || t.y == t.z || t.z == t.x) return;
    const Triangle s = corners(source, t), o = corners(output, t);
    if (isDegenerateTriangle(s[0], s[1], s[2]) || isDegenerateTriangle(o[0], o[1], o[2])) return;
    FaceDistortion& d = faces[f];
    d.measured = true;
    d.weight = area(s);
    for (int k = 0; k < 3; ++k) d.angle += std::fabs(cornerAngle(o, k) - cornerAngle(s, k));
    d.angle *= 180.0 / std::numbers::pi / 3.0;
    d.areaLog = std::fabs(std::log((area(o) / outputTotal) / (d.weight / sourceTotal)));
    d.conformal = conformalRatio(planarEdges(s), planarEdges(o));
  });

  // Serial reduction in face order: the same sums every run.
  Distortion result;
  double weight = 0.0, angle = 0.0, areaLog = 0.0, conformal = 0.0;
  for (const FaceDistortion& d : faces) {
    if (!d.measured) continue;
    weight += d.weight;
    angle += d.weight * d.angle;
    areaLog += d.weight * d.areaLog;
    conformal += d.weight * d.conformal;
    result.maxAngleError = std::max(result.maxAngleError, d.angle);
    result.maxAreaLog = std::max(result.maxAreaLog, d.areaLog);
    result.maxConformal = std::max(result.maxConformal, d.conformal);
  }
  if (weight > 0.0) {
    result.meanAngleError = angle / weight;
    result.meanAreaLog = areaLog / weight;
    result.meanConformal = conformal / weight;
  }
  return result;
}

}  // namespace sdm
