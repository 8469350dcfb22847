// host/param's sphere map on the bundled cow (far from convex: its radial projection folds): every
// spherical triangle positive, and the triangles covering the sphere exactly once; the relaxation
// keeps both, however hard it is pulled.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "core/progress.h"
#include "io/mesh_io.h"
#include "mesh/weld.h"
#include "param/reference_shapes.h"
#include "param/sphere_embedding.h"

using namespace sdm;

namespace {

const WeldedMesh& cow() {
  static const WeldedMesh mesh = weld(readMesh(std::string(SDM_SOURCE_DIR) + "/assets/cow.off"));
  return mesh;
}

// det[a, b, c] as a . (b x c): positive when abc turns counter-clockwise seen from outside.
double orientation(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) { return glm::dot(a, glm::cross(b, c)); }

// The area of a spherical triangle (Van Oosterom and Strackee).
double sphericalArea(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return 2.0 * std::atan2(std::abs(orientation(a, b, c)), 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a));
}

// Checks the embedding: unit vectors, every face positive, areas adding up to the sphere's, and
// each of a few hundred random directions inside exactly one face.
void requireBijective(std::span<const glm::dvec3> sphere, std::span<const glm::uvec3> triangles) {
  for (const glm::dvec3& p : sphere) REQUIRE(std::abs(glm::length(p) - 1.0) < 1e-9);
  std::size_t negative = 0;
  double area = 0.0;
  for (const glm::uvec3& t : triangles) {
    negative += !(orientation(sphere[t.x], sphere[t.y], sphere[t.z]) > 0.0);
    area += sphericalArea(sphere[t.x], sphere[t.y], sphere[t.z]);
  }
  CHECK(negative == 0);
  CHECK(area == Approx(4.0 * std::numbers::pi).epsilon(1e-9));
  std::mt19937 random(3);
  std::normal_distribution<double> gauss;
  std::size_t notOnce = 0;
  for (int k = 0; k < 300; ++k) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(gauss(random), gauss(random), gauss(random)));
    std::size_t inside = 0;
    for (const glm::uvec3& t : triangles) {
      const glm::dvec3 &a = sphere[t.x], &b = sphere[t.y], &c = sphere[t.z];
      inside += orientation(d, a, b) > 0.0 && orientation(d, b, c) > 0.0 && orientation(d, c, a) > 0.0;
    }
    notOnce += inside != 1;
  }
  CHECK(notOnce == 0);
}

}  // namespace

TEST_CASE("the sphere map of the cow is positive on every face and covers the sphere once", "[param]") {
  SilentProgress progress;
  const SphereMap map = embedOnSphere(cow().positions, cow().triangles, {}, progress);
  REQUIRE(map.positions.size() == cow().positions.size());
  CHECK(map.invertedFaces == 0);
  requireBijective(map.positions, cow().triangles);
}

TEST_CASE("the relaxation on the sphere keeps the map one-to-one when pulled hard to random points", "[param]") {
  SilentProgress progress;
  SphereMap map = embedOnSphere(cow().positions, cow().triangles, {}, progress);
  std::mt19937 random(5);
  std::normal_distribution<double> gauss;
  std::vector<glm::dvec3> targets(map.positions.size());
  for (glm::dvec3& t : targets) t = glm::normalize(glm::dvec3(gauss(random), gauss(random), gauss(random)));
  const MeshTopology topology(cow().positions.size(), cow().triangles);
  const ReferenceShapes reference = referenceShapes(cow().positions, cow().triangles, 4.0 * std::numbers::pi);
  const std::vector<glm::dvec3> before = map.positions;
  relaxOnSphere(map.positions, cow().triangles, topology, reference, 1.0, 10, {}, SpherePull{targets, 100.0});
  CHECK(map.positions != before);  // the pull moved it
  requireBijective(map.positions, cow().triangles);
}
