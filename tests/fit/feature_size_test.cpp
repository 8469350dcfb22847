// The feature density (feature_size.h): the local feature size is half the target's thickness or
// half its gap to another part, and a fit with `--density feature` puts more vertices on the
// target's thin parts than a uniform one.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <algorithm>

#include "fit/feature_size.h"
#include "fit/fit_support.h"
#include "mesh/weld.h"
#include "primitives/primitives.h"
#include "support/test_support.h"

using namespace sdm;

namespace {

WeldedMesh sphereMesh() { return weld(makePrimitive(parsePrimitiveSpec("sphere:L3"))); }

// The vertex farthest along `direction`.
std::size_t extreme(const std::vector<glm::vec3>& positions, const glm::vec3& direction) {
  return std::size_t(std::max_element(positions.begin(), positions.end(), [&](const glm::vec3& a, const glm::vec3& b) {
                       return glm::dot(a, direction) < glm::dot(b, direction);
                     }) - positions.begin());
}

// The sphere and a copy of it `offset` along x, as one mesh (the copy's vertices after the sphere's).
struct TwoSpheres {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
};
TwoSpheres twoSpheres(const WeldedMesh& sphere, float offset) {
  TwoSpheres two{sphere.positions, sphere.triangles};
  const auto n = std::uint32_t(sphere.positions.size());
  for (const glm::vec3& p : sphere.positions) two.positions.push_back(p + glm::vec3(offset, 0, 0));
  for (const glm::uvec3& t : sphere.triangles) two.triangles.push_back(t + glm::uvec3(n));
  return two;
}

}  // namespace

TEST_CASE("the local feature size is half the thickness or half the gap", "[fit][density]") {
  const WeldedMesh sphere = sphereMesh();
  const float radius = glm::length(sphere.positions[0]);
  SECTION("a sphere: its radius everywhere, and no vertex denser than uniform") {
    const TargetSurface target(sphere.positions, sphere.triangles);
    for (float size : localFeatureSize(target)) CHECK(size == Approx(radius).epsilon(0.02));
    for (double d : featureSizeDensity(target, 1280)) CHECK(d == 1.0);
  }
  SECTION("a flat ellipsoid: half its thickness at the middle, and denser there") {
    std::vector<glm::vec3> flat = sphere.positions;
    for (glm::vec3& p : flat) p.z *= 0.05f;
    const TargetSurface target(flat, sphere.triangles);
    const std::size_t top = extreme(flat, {0, 0, 1});
    CHECK(localFeatureSize(target)[top] == Approx(0.05 * radius).epsilon(0.05));
    // h = sqrt(4 A / (sqrt(3) 1280)) with A about 2 pi r^2 gives (h / (1.5 * 0.05 r))^2 = 2.
    CHECK(featureSizeDensity(target, 1280)[top] == Approx(2.0).epsilon(0.15));
  }
  SECTION("two spheres 0.2 radii apart: half the gap where they face each other") {
    const TwoSpheres two = twoSpheres(sphere, 2.2f * radius);
    const TargetSurface target(two.positions, two.triangles);
    const std::size_t facing = extreme(sphere.positions, {1, 0, 0});
    CHECK(localFeatureSize(target)[facing] == Approx(0.1 * radius).epsilon(0.05));
  }
}

TEST_CASE("feature density puts more vertices on the cow's thin parts than uniform density", "[fit][density]") {
  FitOptions uniform, feature;
  uniform.density = DensityMode::Uniform;
  feature.density = DensityMode::Feature;
  // The coverage repair moves vertices onto the tips of thin parts under either density (it
  // closes gaps, whatever the density asked for): off, so that the count shows the density's
  // own effect.
  uniform.finishCoverageRounds = feature.finishCoverageRounds = 0;
  const test::FitRun a = test::runFitJob("sphere:L3", test::cgalMesh("cow").string(), uniform);
  const test::FitRun b = test::runFitJob("sphere:L3", test::cgalMesh("cow").string(), feature);
  // Vertices on thin parts: on target faces where the density asks for at least `threshold`
  // times the uniform one (the template's 1,280 faces spread evenly would be that much too large).
  const TargetSurface& target = *a.prepared.target;
  const std::vector<double> density = featureSizeDensity(target, a.prepared.problem.triangles.size());
  auto onThinParts = [&](const test::FitRun& run, double threshold) {
    std::size_t count = 0;
    for (const glm::vec3& p : run.outcome.positions) {
      const TargetPoint q = target.closest(p);
      const glm::uvec3 t = target.triangles()[q.face];
      count += std::max({density[t.x], density[t.y], density[t.z]}) >= threshold;
    }
    return count;
  };
  // Measured on this project's machine: 32 -> 46 vertices where the density is at least 32 (the
  // tail and the horns' tips), 99 -> 114 at 4. The finish's relaxation moves vertices only
  // locally, so the gain is on the thinnest parts.
  INFO("uniform " << onThinParts(a, 32.0) << ", feature " << onThinParts(b, 32.0) << " at 32; " << onThinParts(a, 4.0)
                  << " and " << onThinParts(b, 4.0) << " at 4");
  CHECK(onThinParts(b, 32.0) > onThinParts(a, 32.0));
  CHECK(onThinParts(b, 4.0) > onThinParts(a, 4.0));
  CHECK(b.outcome.report["parameters"]["density"] == "feature");
  CHECK(b.outcome.report["finish"]["feature_density"]["denser_target_vertices"].get<std::size_t>() > 0);
  CHECK(b.quality.flippedFaces <= a.quality.flippedFaces + 2);
}

TEST_CASE("near where the target crosses itself the density is sparse", "[fit][density]") {
  const WeldedMesh sphere = sphereMesh();
  const float radius = glm::length(sphere.positions[0]);
  // Spheres at x = 0 and x = 1.5 r, one target: they cross along the circle x = 0.75 r.
  const TwoSpheres two = twoSpheres(sphere, 1.5f * radius);
  const std::vector<glm::vec3>& positions = two.positions;
  const TargetSurface target(two.positions, two.triangles);
  const std::size_t templateFaces = 1280;
  std::vector<double> density(positions.size(), 3.0);
  const double reach = 2.0, sparse = 0.01;
  const std::size_t count = sparseAtCrossings(target, templateFaces, density, reach, sparse);
  // The template's edge spread evenly over both spheres (area 2 x 4 pi r^2 minus a little).
  const double h = std::sqrt(4.0 * double(target.area()) / (std::sqrt(3.0) * double(templateFaces)));
  // A vertex's distance to the crossing circle (radius sqrt(1 - 0.75^2) r in the plane x = 0.75 r).
  const float circleRadius = radius * std::sqrt(1.0f - 0.75f * 0.75f);
  auto toCircle = [&](const glm::vec3& p) { return std::hypot(p.x - 0.75f * radius, std::hypot(p.y, p.z) - circleRadius); };
  std::size_t sparseSeen = 0;
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const float d = toCircle(positions[v]);
    // The crossing faces reach up to a face's size beyond the circle: only clear cases are judged.
    if (d < float(reach * h)) CHECK(density[v] == sparse);
    if (d > float(reach * h) + 2.0f * float(h)) CHECK(density[v] == 3.0);
    sparseSeen += density[v] == sparse;
  }
  CHECK(count == sparseSeen);
  CHECK(count > 0);
  // One sphere alone crosses nowhere: nothing changes.
  const TargetSurface alone(sphere.positions, sphere.triangles);
  std::vector<double> untouched(sphere.positions.size(), 3.0);
  CHECK(sparseAtCrossings(alone, templateFaces, untouched, reach, sparse) == 0);
  CHECK(std::all_of(untouched.begin(), untouched.end(), [](double d) { return d == 3.0; }));
}
