// makePrimitive: topology, counts, exactness, normals, face quality and determinism of every kind.
#include <catch2/catch.hpp>
#include <cstring>

#include "mesh/mesh_report.h"
#include "primitives/primitive_test_support.h"
#include "primitives/primitives.h"

using namespace sdm;

namespace {

Mesh make(const std::string& spec) {
  return makePrimitive(parsePrimitiveSpec(spec));
}
const Mesh& cached(const std::string& spec) {
  return test::cachedPrimitive(spec);
}

void requireFittableMesh(const std::string& spec, const Mesh& mesh) {
  INFO(spec);
  const MeshReport report = inspectMesh(mesh);
  INFO(firstProblemLine(report, spec));
  REQUIRE(report.fittable());
  CHECK(report.boundaryEdges == 0);
  CHECK(report.nonManifoldEdges == 0);
  CHECK(report.nonManifoldVertices == 0);
  CHECK(report.degenerateFaces == 0);
  CHECK(report.duplicateVertices == 0);
  CHECK(report.components == 1);
  REQUIRE(report.genus.has_value());
  CHECK(*report.genus == 0);
  REQUIRE(report.signedVolume.has_value());
  CHECK(*report.signedVolume > 0.0);
  REQUIRE(mesh.normals.size() == mesh.positions.size());
}

// Each vertex normal is unit length and agrees with the faces around it.
void checkNormalsOutward(const std::string& spec, const Mesh& mesh, double minimumAgreement) {
  INFO(spec);
  std::vector<glm::dvec3> faceSum(mesh.positions.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) faceSum[t[k]] += test::faceNormal(mesh, t);
  double worstLength = 0.0, worstAgreement = 1.0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    worstLength = std::max(worstLength, std::abs(glm::length(glm::dvec3(mesh.normals[v])) - 1.0));
    worstAgreement =
        std::min(worstAgreement, glm::dot(glm::dvec3(mesh.normals[v]), glm::normalize(faceSum[v])));
  }
  CHECK(worstLength < 1e-6);
  CHECK(worstAgreement > minimumAgreement);
}

bool bitIdentical(const Mesh& a, const Mesh& b) {
  auto same = [](const auto& x, const auto& y) {
    return x.size() == y.size() &&
           (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0);
  };
  return same(a.positions, b.positions) && same(a.triangles, b.triangles) && same(a.normals, b.normals);
}

}  // namespace

TEST_CASE("icosphere has 10*4^L+2 vertices for levels 0 to 6", "[primitives][mesh]") {
  for (int level = 0; level <= 6; ++level) {
    const Mesh mesh = make("sphere:L" + std::to_string(level));
    const std::size_t expected = 10 * (std::size_t{1} << (2 * level)) + 2;
    CHECK(mesh.vertexCount() == expected);
    CHECK(mesh.faceCount() == 2 * expected - 4);  // Euler: F = 2V - 4 on a closed genus-0 triangle mesh
  }
}

TEST_CASE("every sphere vertex lies on the radius", "[primitives][mesh]") {
  for (const char* spec : {"sphere:L5", "sphere:L3,r=0.01", "sphere:L4,r=250,center=1x-2x3"}) {
    INFO(spec);
    const PrimitiveSpec parsed = parsePrimitiveSpec(spec);
    const Mesh mesh = makePrimitive(parsed);
    double worst = 0.0;
    for (const glm::vec3& p : mesh.positions)
      worst = std::max(
          worst, std::abs(glm::distance(glm::dvec3(p), glm::dvec3(parsed.center)) / parsed.radius - 1.0));
    CHECK(worst < 1e-6);
  }
}

TEST_CASE("every kind is fittable at several sizes and resolutions", "[primitives][mesh]") {
  const char* specs[] = {
      "sphere:L0",
      "sphere:L1",
      "sphere",
      "sphere:L3,r=0.2,center=5x5x5",
      "ellipsoid:L0",
      "ellipsoid",
      "ellipsoid:L3,radii=3x1x0.5",
      "ellipsoid:L2,radii=1x1x1",
      "cylinder",
      "cylinder:segments=3",
      "cylinder:segments=8",
      "cylinder:r=0.1,h=3,segments=24",
      "cylinder:r=2,h=0.2,segments=40",
      "capsule",
      "capsule:r=0.5,h=2",
      "capsule:r=0.5,h=1.01",
      "capsule:segments=3",
      "capsule:r=0.2,h=3,segments=12",
      "box",
      "box:res=1",
      "box:res=2",
      "box:size=1x2x3,res=10",
      "box:size=0.1x1x1,res=16",
      "humanoid:res=24",
      "humanoid",
      "humanoid:h=0.5,res=24,center=1x1x1",
      "quadruped:res=24",
      "quadruped",
      "quadruped:size=2x1x1,res=24",
  };
  for (const char* spec : specs) requireFittableMesh(spec, cached(spec));
}

TEST_CASE("the implicit templates stay fittable across resolutions", "[primitives][mesh][slow]") {
  for (int res : {25, 29, 35, 41, 56, 72}) {
    for (const char* kind : {"humanoid", "quadruped"}) {
      const std::string spec = std::string(kind) + ":res=" + std::to_string(res);
      const Mesh mesh = make(spec);
      requireFittableMesh(spec, mesh);
      CHECK(test::minTriangleAngleDegrees(mesh) > 25.0);
    }
  }
}

TEST_CASE("primitives are centred at the spec's center", "[primitives][mesh]") {
  for (const char* spec : {"sphere:center=1x2x3", "ellipsoid:center=1x2x3", "cylinder:center=1x2x3",
                           "capsule:r=0.5,center=1x2x3", "box:size=1x2x3,center=1x2x3",
                           "humanoid:res=24,center=1x2x3", "quadruped:res=24,center=1x2x3"}) {
    INFO(spec);
    const MeshReport report = inspectMesh(make(spec));
    const glm::dvec3 middle = 0.5 * (glm::dvec3(report.boundsMin) + glm::dvec3(report.boundsMax));
    // Exact for the closed forms; polygonized templates miss their design bounds by a fraction of a cell.
    CHECK(glm::distance(middle, glm::dvec3(1.0, 2.0, 3.0)) < 0.02 * report.diagonal());
  }
}

TEST_CASE("primitives have the documented dimensions", "[primitives][mesh]") {
  auto extent = [](const Mesh& mesh) {
    const MeshReport report = inspectMesh(mesh);
    return glm::dvec3(report.boundsMax) - glm::dvec3(report.boundsMin);
  };
  CHECK(glm::distance(extent(make("cylinder:r=0.5,h=3")), glm::dvec3(1.0, 1.0, 3.0)) < 1e-6);
  CHECK(glm::distance(extent(make("capsule:r=0.5,h=3")), glm::dvec3(1.0, 1.0, 3.0)) < 1e-6);
  CHECK(extent(make("box:size=1x2x3")) == glm::dvec3(1.0, 2.0, 3.0));
  const glm::dvec3 ellipsoid = extent(make("ellipsoid:L5"));
  CHECK(glm::distance(ellipsoid, glm::dvec3(2.0, 1.5, 1.0)) < 0.01);
  const glm::dvec3 humanoid = extent(cached("humanoid"));
  CHECK(humanoid.z == Approx(2.0).epsilon(0.02));
  CHECK(humanoid.x == Approx(1.6).epsilon(0.03));
  CHECK(humanoid.y == Approx(0.48).epsilon(0.05));
  const glm::dvec3 quadruped = extent(cached("quadruped"));
  CHECK(quadruped.x == Approx(1.455).epsilon(0.03));
  CHECK(quadruped.y == Approx(0.37).epsilon(0.05));
  CHECK(quadruped.z == Approx(1.05).epsilon(0.03));
}

TEST_CASE("box faces share their edges: no vertex is repeated", "[primitives][mesh]") {
  for (int res : {1, 2, 5, 48}) {
    const Mesh mesh = make("box:res=" + std::to_string(res));
    const std::size_t n = static_cast<std::size_t>(res);
    CHECK(mesh.vertexCount() == 6 * n * n + 2);  // (n+1)^3 - (n-1)^3
    CHECK(mesh.faceCount() == 12 * n * n);
    CHECK(inspectMesh(mesh).duplicateVertices == 0);
  }
}

TEST_CASE("analytic-shape vertices carry their exact outward normals", "[primitives][mesh]") {
  for (const char* spec : {"sphere", "ellipsoid", "cylinder", "capsule:r=0.5,h=2", "box:res=8"}) {
    const Mesh mesh = make(spec);
    // Box edges and cylinder rims carry a normal halfway between their faces (cos 45 = 0.707;
    // a box corner's is 54.7 degrees from each face).
    checkNormalsOutward(spec, mesh, 0.55);
    const auto surface = makeAnalyticSurface(parsePrimitiveSpec(spec));
    REQUIRE(surface);
    double worst = 0.0;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const glm::vec3 n = mesh.normals[v];
      // Stepping along the normal leaves the solid; stepping against it enters.
      const float step = 1e-3f;
      if (!(surface->signedDistance(mesh.positions[v] + step * n) > 0.0f &&
            surface->signedDistance(mesh.positions[v] - step * n) < 0.0f))
        worst = std::max(worst, 1.0);
    }
    INFO(spec);
    CHECK(worst == 0.0);
  }
}

TEST_CASE("template vertex normals are unit and outward", "[primitives][mesh]") {
  for (const char* spec : {"humanoid", "quadruped"}) checkNormalsOutward(spec, cached(spec), 0.8);
}

TEST_CASE("faces are well shaped", "[primitives][mesh]") {
  struct Bound {
    const char* spec;
    double degrees;  // measured values in the comments
  };
  const Bound bounds[] = {
      {"sphere:L0", 59.9},  // 60.0
      {"sphere:L6", 50.0},  // 54.0
      {"ellipsoid", 28.0},  // 31.3 (the icosphere stretched 1 : 0.75 : 0.5)
      {"cylinder", 30.0},   // 33.8
      {"cylinder:r=0.5,h=4,segments=32", 30.0},
      {"capsule", 30.0},                         // 32.8
      {"capsule:r=0.5,h=3,segments=100", 25.0},  // 27.7
      {"box", 44.9},                             // 45.0
      {"box:size=1x2x3,res=10", 35.0},           // 40.6
      {"humanoid", 25.0},                        // 35.4; 29 or more for every resolution 24..72
      {"humanoid:res=24", 25.0},                 // 32.5
      {"quadruped", 25.0},                       // 32.3; 29.6 or more for every resolution 24..72
  };
  for (const Bound& bound : bounds) {
    INFO(bound.spec);
    CHECK(test::minTriangleAngleDegrees(cached(bound.spec)) > bound.degrees);
  }
}

TEST_CASE("the same spec gives the bit-identical mesh", "[primitives][mesh]") {
  for (const char* spec : {"sphere:L3", "ellipsoid:L3", "cylinder:segments=20", "capsule:segments=20",
                           "box:res=6", "humanoid:res=24", "quadruped:res=24"}) {
    INFO(spec);
    CHECK(bitIdentical(make(spec), make(spec)));
  }
}

TEST_CASE("the humanoid's limbs stay apart", "[primitives][mesh]") {
  // Design frame of humanoidParts(): unit height, feet at 0. Between the legs (below the crotch)
  // and between each arm and the body (near the hands) no surface may pass.
  const float height = 2.0f;  // the default
  const Mesh& mesh = cached("humanoid");
  std::size_t betweenLegs = 0, betweenArmAndBody = 0, legVertices = 0;
  for (const glm::vec3& world : mesh.positions) {
    const glm::vec3 p = world / height + glm::vec3(0.0f, 0.0f, 0.5f);
    if (p.z > 0.05f && p.z < 0.33f) {
      ++legVertices;
      betweenLegs += std::abs(p.x) < 0.025f;
    }
    if (p.z > 0.46f && p.z < 0.50f) betweenArmAndBody += std::abs(p.x) > 0.16f && std::abs(p.x) < 0.20f;
  }
  CHECK(legVertices > 100);
  CHECK(betweenLegs == 0);
  CHECK(betweenArmAndBody == 0);
}

TEST_CASE("the quadruped's legs stay apart", "[primitives][mesh]") {
  const Mesh& mesh = cached("quadruped");
  const MeshReport report = inspectMesh(mesh);
  std::size_t betweenLeftAndRight = 0, betweenFrontAndBack = 0, legVertices = 0;
  for (const glm::vec3& p : mesh.positions) {
    const float aboveFeet = p.z - report.boundsMin.z;
    if (aboveFeet > 0.1f && aboveFeet < 0.35f) {  // below the body, above the feet
      ++legVertices;
      betweenLeftAndRight += std::abs(p.y) < 0.03f;
      // Legs stand at x = +-0.31 about the body's centre, which is 0.0375 behind the bounding box's.
      betweenFrontAndBack += std::abs(p.x + 0.0375f) < 0.2f;
    }
  }
  CHECK(legVertices > 100);
  CHECK(betweenLeftAndRight == 0);
  CHECK(betweenFrontAndBack == 0);
}

TEST_CASE("a template that would need a huge grid is refused up front", "[primitives][mesh]") {
  CHECK_THROWS_WITH(make("quadruped:size=1x0.01x1"), Catch::Contains("sampling grid would be too large"));
}

TEST_CASE("large primitives are built whole and fittable", "[primitives][mesh][slow]") {
  // How fast they are built is measured by tools/bench, not here.
  const Mesh sphere = make("sphere:L7");
  CHECK(sphere.vertexCount() == 163842);
  CHECK(inspectMesh(sphere).fittable());
  const Mesh humanoid = make("humanoid");
  CHECK(inspectMesh(humanoid).fittable());
}

TEST_CASE("sphere levels up to 8 are supported", "[primitives][mesh][slow]") {
  const Mesh mesh = make("sphere:L8");
  CHECK(mesh.vertexCount() == 655362);
  CHECK(mesh.faceCount() == 2 * mesh.vertexCount() - 4);
  double worst = 0.0;
  for (const glm::vec3& p : mesh.positions)
    worst = std::max(worst, std::abs(glm::length(glm::dvec3(p)) - 1.0));
  CHECK(worst < 1e-6);
  CHECK(test::minTriangleAngleDegrees(mesh) > 50.0);
}
