// evaluateQuality() on spheres whose answers follow from geometry: the icosphere against its own
// exact sphere (distances = chord sag), reversed, shrunk, and with a vertex pushed through.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "eval/quality.h"
#include "primitives/primitives.h"

using namespace sdm;

namespace {

struct SphereCase {
  PrimitiveSpec spec = parsePrimitiveSpec("sphere:L3");
  Mesh mesh = makePrimitive(spec);
  TargetSurface target{mesh.positions, mesh.triangles, makeAnalyticSurface(spec)};
};

// The deepest point of a face below the unit sphere is the foot of the perpendicular from the
// centre (inside the face for an icosphere's near-equilateral faces): sag = r - plane distance.
double maxChordSag(const Mesh& mesh, double radius) {
  double sag = 0.0;
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    sag = std::max(sag, radius - std::fabs(glm::dot(a, n)));
  }
  return sag;
}

QualityOptions fewSamples() {
  QualityOptions options;
  options.samples = 20000;
  return options;
}

}  // namespace

TEST_CASE("an icosphere against its exact sphere: distances are the chord sag", "[eval][quality]") {
  const SphereCase sphere;
  const double sag = maxChordSag(sphere.mesh, 1.0);
  const QualityReport r = evaluateQuality(sphere.mesh.positions, sphere.mesh.triangles, sphere.target);
  CHECK(r.faces == sphere.mesh.faceCount());
  CHECK(r.flippedFaces == 0);
  CHECK(r.flippedFaceList.empty());
  CHECK(r.degenerateFaces == 0);
  CHECK(r.selfIntersectingPairs == 0);
  INFO("chord sag " << sag << ", output->target max " << r.outputToTarget.max << ", target->output max "
                    << r.targetToOutput.max);
  // 100,000 samples come within a small fraction of each face's centre, where the sag peaks.
  CHECK(r.outputToTarget.max <= sag * 1.001 + 1e-6);
  CHECK(r.outputToTarget.max >= sag * 0.97);
  CHECK(r.targetToOutput.max <= sag * 1.001 + 1e-6);
  CHECK(r.targetToOutput.max >= sag * 0.97);
  CHECK(r.outputToTarget.mean > 0.0);
  CHECK(r.outputToTarget.mean < r.outputToTarget.p95);
  CHECK(r.outputToTarget.p95 <= r.outputToTarget.max);
  CHECK(r.coverage == 1.0);
  CHECK(r.targetDiagonal == Approx(2.0 * std::sqrt(3.0)).epsilon(0.05));
  CHECK(r.coverageDistance == Approx(0.01 * r.targetDiagonal));
  CHECK(r.errorD < 1e-10);  // the control points are the mesh's own vertices
  CHECK_FALSE(r.distortion.has_value());
}

TEST_CASE("reversing every face flips every face", "[eval][quality]") {
  SphereCase sphere;
  std::vector<glm::uvec3> reversed = sphere.mesh.triangles;
  for (glm::uvec3& t : reversed) std::swap(t.y, t.z);
  const QualityReport r = evaluateQuality(sphere.mesh.positions, reversed, sphere.target, fewSamples());
  CHECK(r.flippedFaces == r.faces);
  REQUIRE(r.flippedFaceList.size() == r.faces);
  CHECK(r.flippedFaceList.front() == 0);
  CHECK(r.flippedFaceList.back() == r.faces - 1);
  CHECK(r.selfIntersectingPairs == 0);
  CHECK(r.coverage == 1.0);  // the surface is still where it was
}

TEST_CASE("a sphere shrunk by 10 % is 0.1 r away everywhere and covers nothing", "[eval][quality]") {
  const SphereCase sphere;
  const double sag = maxChordSag(sphere.mesh, 1.0);
  std::vector<glm::vec3> shrunk = sphere.mesh.positions;
  for (glm::vec3& p : shrunk) p *= 0.9f;
  const QualityReport r = evaluateQuality(shrunk, sphere.mesh.triangles, sphere.target, fewSamples());
  CHECK(r.flippedFaces == 0);
  // Vertices sit 0.1 inside; points inside faces up to 0.9 * sag further.
  for (const DistanceStats* d : {&r.outputToTarget, &r.targetToOutput}) {
    CHECK(d->mean >= 0.1 - 1e-5);
    CHECK(d->mean <= 0.1 + 0.9 * sag);
    CHECK(d->max <= 0.1 + 0.9 * sag + 1e-5);
    CHECK(d->p95 >= 0.1 - 1e-5);
  }
  REQUIRE(0.1 > 0.01 * r.targetDiagonal);
  CHECK(r.coverage == 0.0);
  // Control points on the target's vertices sit straight above the shrunk vertices, where no
  // face's perpendicular foot lies inside the face: eq. 3 leaves them all out.
  CHECK(r.errorD == 0.0);
  // Area resamples mostly lie above face interiors, about 0.1 r from their face's plane: with the
  // fitter's reach (the default), (0.1 r)^2 / 3 per vertex.
  const TargetSurface resampled(sphere.mesh.positions, sphere.mesh.triangles, makeAnalyticSurface(sphere.spec), 5000);
  const double perVertex = 0.01 / 3.0, vertices = double(shrunk.size());
  const double reached = evaluateQuality(shrunk, sphere.mesh.triangles, resampled, fewSamples()).errorD;
  CHECK(reached > 0.8 * perVertex * vertices);
  CHECK(reached < std::pow(0.1 + sag, 2) / 3.0 * vertices);
  // Unbounded (the paper's search), points outside a vertex find faces across the sphere instead.
  QualityOptions unboundedOptions = fewSamples();
  unboundedOptions.errorDMaxDistance = resampled.diagonal();
  const double unbounded = evaluateQuality(shrunk, sphere.mesh.triangles, resampled, unboundedOptions).errorD;
  CHECK(unbounded > 5.0 * reached);
  const nlohmann::json j = r.toJson();
  CHECK(j["output_to_target"]["mean_percent"].get<double>() == Approx(100.0 * r.outputToTarget.mean / r.targetDiagonal));
}

TEST_CASE("a vertex pushed through the opposite side is seen as self-intersections", "[eval][quality]") {
  SphereCase sphere;
  std::vector<glm::vec3> pushed = sphere.mesh.positions;
  pushed[0] *= -1.3f;
  const QualityReport r = evaluateQuality(pushed, sphere.mesh.triangles, sphere.target, fewSamples());
  CHECK(r.selfIntersectingPairs > 0);
  // The spike's tip is 0.3 r outside; its faces pass close to the centre, about r from the surface.
  CHECK(r.outputToTarget.max > 0.3);
  CHECK(r.outputToTarget.max <= 1.0 + 1e-6);
  CHECK(r.coverage < 1.0);  // the far side's faces moved away with the vertex
}

TEST_CASE("figures depend only on the seed", "[eval][quality]") {
  const SphereCase sphere;
  const QualityOptions options = fewSamples();
  const QualityReport a = evaluateQuality(sphere.mesh.positions, sphere.mesh.triangles, sphere.target, options);
  const QualityReport b = evaluateQuality(sphere.mesh.positions, sphere.mesh.triangles, sphere.target, options);
  CHECK(a.toJson() == b.toJson());
  QualityOptions other = options;
  other.seed = 7;
  const QualityReport c = evaluateQuality(sphere.mesh.positions, sphere.mesh.triangles, sphere.target, other);
  CHECK(c.outputToTarget.mean != a.outputToTarget.mean);
  CHECK(c.outputToTarget.mean == Approx(a.outputToTarget.mean).epsilon(0.02));
}

TEST_CASE("distortion of a mesh against itself is none", "[eval][distortion]") {
  const SphereCase sphere;
  const QualityReport r =
      evaluateQuality(sphere.mesh.positions, sphere.mesh.triangles, sphere.target, fewSamples(), sphere.mesh.positions);
  REQUIRE(r.distortion.has_value());
  CHECK(r.distortion->maxAngleError == Approx(0.0).margin(1e-9));
  CHECK(r.distortion->maxAreaLog == Approx(0.0).margin(1e-12));
  CHECK(r.distortion->meanConformal == Approx(1.0).epsilon(1e-12));
  CHECK(r.distortion->maxConformal == Approx(1.0).epsilon(1e-9));
  CHECK(r.toJson()["distortion"]["max_conformal"].get<double>() == Approx(1.0));
}

TEST_CASE("distortion of a stretched square: conformal ratio 2, no relative area change", "[eval][distortion]") {
  const std::vector<glm::vec3> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<glm::vec3> stretched = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  const std::vector<glm::uvec3> triangles = {{0, 1, 2}, {0, 2, 3}};
  const Distortion d = measureDistortion(square, stretched, triangles);
  CHECK(d.meanConformal == Approx(2.0));
  CHECK(d.maxConformal == Approx(2.0));
  CHECK(d.maxAreaLog == Approx(0.0).margin(1e-12));
  // Corners 45-90-45 become atan(1/2)-90-atan(2) (in degrees): mean change (2 * 18.43) / 3.
  const double expected = 2.0 * (45.0 - std::atan(0.5) * 180.0 / std::numbers::pi) / 3.0;
  CHECK(d.meanAngleError == Approx(expected));
  CHECK(d.maxAngleError == Approx(expected));
  // Tripling the second triangle: shares 1/2, 1/2 become 1/4, 3/4.
  const std::vector<glm::vec3> moved = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 3, 0}};
  const Distortion a = measureDistortion(square, moved, triangles);
  CHECK(a.maxAreaLog == Approx(std::log(2.0)));
  CHECK(a.meanAreaLog == Approx(0.5 * (std::log(2.0) + std::log(1.5))));
}

TEST_CASE("vertex distances are distances to the target", "[eval][quality]") {
  const SphereCase sphere;
  const std::vector<glm::vec3> points = {{0, 0, 0.5f}, {2, 0, 0}, {0, -1, 0}};
  const std::vector<float> d = vertexDistances(points, sphere.target);
  REQUIRE(d.size() == 3);
  CHECK(d[0] == Approx(0.5).margin(1e-6));
  CHECK(d[1] == Approx(1.0).margin(1e-6));
  CHECK(d[2] == Approx(0.0).margin(1e-6));
}

TEST_CASE("a point-cloud target: its points are the target samples", "[eval][quality]") {
  const SphereCase sphere;
  const Mesh fine = makePrimitive(parsePrimitiveSpec("sphere:L4"));
  const TargetSurface cloud(fine.positions, fine.positions);  // unit sphere: normal = position
  const QualityReport r = evaluateQuality(sphere.mesh.positions, sphere.mesh.triangles, cloud, fewSamples());
  CHECK(r.flippedFaces == 0);
  CHECK(r.coverage == 1.0);
  CHECK(r.targetToOutput.max <= maxChordSag(sphere.mesh, 1.0) + 1e-5);
}
