#include "fit/sphere_maps.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "core/stopwatch.h"
#include "core/tuning.h"
#include "param/progressive_embedding.h"
#include "param/sphere_embedding.h"
#include "param/star_shape.h"

namespace sdm {
namespace {

using glm::dvec3;

glm::vec3 areaCentroid(std::span<const glm::vec3> p, std::span<const glm::uvec3> triangles) {
  glm::dvec3 sum(0.0);
  double total = 0.0;
  for (const glm::uvec3& t : triangles) {
    const double a = 0.5 * glm::length(glm::cross(glm::dvec3(p[t.y] - p[t.x]), glm::dvec3(p[t.z] - p[t.x])));
    sum += a * glm::dvec3(p[t.x] + p[t.y] + p[t.z]) / 3.0;
    total += a;
  }
  return glm::vec3(total > 0.0 ? sum / total : glm::dvec3(0.0));
}

// How unevenly the radial projection spreads a surface's area over the sphere: the ratio of the
// 95th to the 5th area-weighted percentile of (share of the sphere) / (share of the surface) per
// face. 1 for a sphere; about 4 for a capped cylinder, whose caps shrink to small polar caps.
double radialAreaSpread(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                        std::span<const dvec3> sphere) {
  std::vector<std::pair<double, double>> ratioAndArea(triangles.size());
  double surfaceTotal = 0.0, sphereTotal = 0.0;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const glm::uvec3 t = triangles[f];
    const double surface = 0.5 * glm::length(glm::cross(dvec3(positions[t.y] - positions[t.x]), dvec3(positions[t.z] - positions[t.x])));
    const double onSphere = 0.5 * glm::length(glm::cross(sphere[t.y] - sphere[t.x], sphere[t.z] - sphere[t.x]));
    ratioAndArea[f] = {onSphere / std::max(surface, 1e-300), surface};
    surfaceTotal += surface;
    sphereTotal += onSphere;
  }
  if (!(surfaceTotal > 0.0) || !(sphereTotal > 0.0)) return std::numeric_limits<double>::infinity();
  std::sort(ratioAndArea.begin(), ratioAndArea.end());
  auto percentile = [&](double q) {
    double covered = 0.0;
    for (const auto& [ratio, area] : ratioAndArea)
      if ((covered += area) >= q * surfaceTotal) return ratio;
    return ratioAndArea.back().first;
  };
  return percentile(0.95) / std::max(percentile(0.05), 1e-300);
}

// A surface's sphere map: radial projection when that is one-to-one (star-shaped about its
// centroid) and spreads area nearly evenly, else the progressive embedding with area weight
// `lambda`.
std::vector<dvec3> sphereMapOf(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles, double lambda,
                               bool& radial, ProgressSink& progress) {
  const glm::vec3 centre = areaCentroid(positions, triangles);
  radial = isStarShaped(positions, triangles, centre);
  if (radial) {
    std::vector<dvec3> sphere(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) sphere[i] = glm::normalize(dvec3(positions[i] - centre));
    if (countInvertedOnSphere(sphere, triangles) == 0 && radialAreaSpread(positions, triangles, sphere) <= tuning::kRadialAreaSpread)
      return sphere;
    radial = false;
  }
  SphereMapOptions options;
  options.lambda = lambda;
  return embedOnSphere(positions, triangles, options, progress).positions;
}

}  // namespace

TargetSphereMap targetSphereMap(const TargetSurface& target, ProgressSink& progress) {
  const auto started = Clock::now();
  TargetSphereMap map;
  map.sphere = sphereMapOf(target.positions(), target.triangles(), tuning::kTargetMapLambda, map.radial, progress);
  map.seconds = secondsSince(started);
  return map;
}

TemplateSphereMap templateSphereMap(std::span<const glm::vec3> rest, std::span<const glm::uvec3> triangles, double lambda,
                            ProgressSink& progress) {
  const auto started = Clock::now();
  TemplateSphereMap map;
  map.sphere = sphereMapOf(rest, triangles, lambda, map.radial, progress);
  map.lambda = lambda;
  map.seconds = secondsSince(started);
  return map;
}

glm::dmat3 tilted(const glm::dmat3& turn, std::uint64_t seed, int attempt) {
  std::mt19937_64 random(seed * 0x9e3779b97f4a7c15ull + std::uint64_t(attempt));
  std::normal_distribution<double> gauss;
  dvec3 axis(gauss(random), gauss(random), gauss(random));
  axis = glm::length(axis) > 0.0 ? glm::normalize(axis) : dvec3(0.0, 0.0, 1.0);
  const double angle = tuning::kRetryTiltDegrees * 3.14159265358979323846 / 180.0, c = std::cos(angle), s = std::sin(angle);
  // Rodrigues: R = c I + s [axis]x + (1 - c) axis axis^T (column-major).
  glm::dmat3 r(c);
  r += (1.0 - c) * glm::outerProduct(axis, axis);
  r[1][0] -= s * axis.z, r[2][0] += s * axis.y;
  r[0][1] += s * axis.z, r[2][1] -= s * axis.x;
  r[0][2] -= s * axis.y, r[1][2] += s * axis.x;
  return r * turn;
}

}  // namespace sdm
