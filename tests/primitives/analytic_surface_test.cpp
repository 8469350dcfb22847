// makeAnalyticSurface: exact closest points, checked against dense samples of the surface.
#include <catch2/catch.hpp>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <random>

#include "primitives/primitives.h"

using namespace sdm;

namespace {

struct Shape {
  const char* spec;       // the analytic shape
  const char* denseSpec;  // the same shape, finely meshed: its vertices sample the surface
};

// Shapes off the origin and with unequal axes, so that no symmetry hides a mistake.
const Shape kShapes[] = {
    {"sphere:r=0.8,center=0.3x-0.2x0.1", "sphere:L6,r=0.8,center=0.3x-0.2x0.1"},
    {"ellipsoid:radii=1x0.6x0.3,center=0.2x0.1x-0.3", "ellipsoid:L6,radii=1x0.6x0.3,center=0.2x0.1x-0.3"},
    {"ellipsoid:radii=0.5x0.5x1", "ellipsoid:L6,radii=0.5x0.5x1"},
    {"cylinder:r=0.6,h=1.5,center=0.1x0.2x0.3", "cylinder:r=0.6,h=1.5,segments=200,center=0.1x0.2x0.3"},
    {"capsule:r=0.4,h=1.8,center=-0.2x0x0.1", "capsule:r=0.4,h=1.8,segments=200,center=-0.2x0x0.1"},
    {"box:size=1x0.7x0.4,center=0.1x-0.1x0.2", "box:size=1x0.7x0.4,res=100,center=0.1x-0.1x0.2"},
};

double nearestSample(const Mesh& dense, const glm::vec3& query) {
  double best = 1e30;
  const glm::dvec3 q(query);
  for (const glm::vec3& p : dense.positions) best = std::min(best, glm::distance(q, glm::dvec3(p)));
  return best;
}

// Random queries around the shape: inside, just outside and far away, in proportion to its size.
std::vector<glm::vec3> randomQueries(const Mesh& dense, int count, unsigned seed) {
  glm::vec3 lo = dense.positions.front(), hi = lo;
  for (const glm::vec3& p : dense.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 middle = 0.5f * (lo + hi), half = 0.5f * (hi - lo);
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::vector<glm::vec3> queries;
  for (int i = 0; i < count; ++i) {
    const float reach = i % 3 == 0 ? 0.8f : (i % 3 == 1 ? 1.3f : 3.0f);
    queries.push_back(middle + reach * half * glm::vec3(unit(random), unit(random), unit(random)));
  }
  return queries;
}

}  // namespace

TEST_CASE("closest points are on the surface and no farther than any surface sample",
          "[primitives][analytic]") {
  for (const Shape& shape : kShapes) {
    INFO(shape.spec);
    const PrimitiveSpec spec = parsePrimitiveSpec(shape.spec);
    const auto surface = makeAnalyticSurface(spec);
    REQUIRE(surface);
    const Mesh dense = makePrimitive(parsePrimitiveSpec(shape.denseSpec));
    int inside = 0, outside = 0;
    for (const glm::vec3& query : randomQueries(dense, 60, 7)) {
      INFO("query " << query.x << " " << query.y << " " << query.z);
      const SurfacePoint closest = surface->closestPoint(query);
      const double distance = glm::distance(glm::dvec3(query), glm::dvec3(closest.point));
      // On the surface.
      CHECK(std::abs(surface->signedDistance(closest.point)) < 2e-6);
      // Minimal: the dense vertices all lie on the surface, so none may be closer.
      CHECK(distance <= nearestSample(dense, query) + 1e-5);
      // Consistent with the signed distance, whose sign says inside or outside.
      const float signedDistance = surface->signedDistance(query);
      CHECK(std::abs(signedDistance) == Approx(distance).margin(1e-5));
      (signedDistance < 0.0f ? inside : outside)++;
      // Unit normal, pointing out of the solid.
      CHECK(glm::length(closest.normal) == Approx(1.0f).margin(1e-6));
      CHECK(surface->signedDistance(closest.point + 1e-3f * closest.normal) > 0.0f);
      CHECK(surface->signedDistance(closest.point - 1e-3f * closest.normal) < 0.0f);
    }
    CHECK(inside > 5);
    CHECK(outside > 5);
  }
}

TEST_CASE("dense samples come close to the analytic distance", "[primitives][analytic]") {
  // The converse of minimality: the analytic distance is not too small either, i.e. the samples
  // and the analytic surface describe the same shape.
  for (const Shape& shape : kShapes) {
    INFO(shape.spec);
    const PrimitiveSpec spec = parsePrimitiveSpec(shape.spec);
    const auto surface = makeAnalyticSurface(spec);
    const Mesh dense = makePrimitive(parsePrimitiveSpec(shape.denseSpec));
    for (const glm::vec3& query : randomQueries(dense, 30, 11)) {
      const double distance =
          glm::distance(glm::dvec3(query), glm::dvec3(surface->closestPoint(query).point));
      CHECK(nearestSample(dense, query) < distance + 0.02);
    }
  }
}

TEST_CASE("a sphere's closest point is exactly at the radius", "[primitives][analytic]") {
  const auto sphere = makeAnalyticSurface(parsePrimitiveSpec("sphere:r=2,center=1x2x3"));
  const glm::vec3 center(1.0f, 2.0f, 3.0f);
  for (const glm::vec3& query :
       {glm::vec3(10.0f, -3.0f, 0.5f), glm::vec3(1.1f, 2.0f, 3.0f), glm::vec3(1.0f, 2.0f, 7.0f)}) {
    const SurfacePoint p = sphere->closestPoint(query);
    CHECK(glm::distance(p.point, center) == Approx(2.0f).epsilon(1e-6));
    CHECK(glm::length(p.normal - glm::normalize(query - center)) < 1e-6f);
  }
  // From the centre every direction is closest; any point at the radius will do.
  const SurfacePoint fromCentre = sphere->closestPoint(center);
  CHECK(glm::distance(fromCentre.point, center) == Approx(2.0f).epsilon(1e-6));
  CHECK(sphere->signedDistance(center) == Approx(-2.0f));
}

TEST_CASE("ellipsoid queries at the centre, on the axes and on the principal planes",
          "[primitives][analytic]") {
  const auto ellipsoid = makeAnalyticSurface(parsePrimitiveSpec("ellipsoid:radii=1x0.75x0.5"));
  // From the centre the nearest point ends the shortest axis.
  SurfacePoint p = ellipsoid->closestPoint(glm::vec3(0.0f));
  CHECK(std::abs(p.point.z) == Approx(0.5f));
  CHECK(glm::length(glm::vec2(p.point.x, p.point.y)) < 1e-6f);
  CHECK(ellipsoid->signedDistance(glm::vec3(0.0f)) == Approx(-0.5f));
  // Outside on each axis: the axis end, normal along the axis.
  for (int axis = 0; axis < 3; ++axis) {
    const glm::vec3 radii(1.0f, 0.75f, 0.5f);
    glm::vec3 query(0.0f), expected(0.0f);
    query[axis] = -3.0f;
    expected[axis] = -radii[axis];
    p = ellipsoid->closestPoint(query);
    CHECK(glm::distance(p.point, expected) < 1e-6f);
    CHECK(p.normal[axis] == Approx(-1.0f));
    CHECK(ellipsoid->signedDistance(query) == Approx(3.0f - radii[axis]));
  }
  // Inside on the long axis, near the centre: the closest point leaves the axis (it is on the
  // medial axis' far side), towards the shortest semi-axis.
  p = ellipsoid->closestPoint(glm::vec3(0.2f, 0.0f, 0.0f));
  CHECK(std::abs(p.point.z) > 0.3f);
  const double distance = glm::distance(glm::dvec3(p.point), glm::dvec3(0.2, 0.0, 0.0));
  CHECK(distance < 0.5);  // better than going straight up from the query (0.5 * sqrt(1 - 0.04))
  // On a principal plane, outside.
  p = ellipsoid->closestPoint(glm::vec3(1.5f, 1.0f, 0.0f));
  CHECK(std::abs(p.point.z) < 1e-6f);
  CHECK(std::abs(ellipsoid->signedDistance(p.point)) < 1e-6f);
}

TEST_CASE("ellipsoid queries on principal planes and axes are still minimal", "[primitives][analytic]") {
  // Zero coordinates take the special branches of the distance computation.
  for (const char* radii : {"1x0.6x0.3", "0.5x0.5x1", "0.4x0.8x0.4"}) {
    INFO(radii);
    const std::string spec = std::string("ellipsoid:radii=") + radii;
    const auto surface = makeAnalyticSurface(parsePrimitiveSpec(spec));
    const Mesh dense = makePrimitive(parsePrimitiveSpec(spec + ",L6"));
    std::mt19937 random(3);
    std::uniform_real_distribution<float> unit(-1.2f, 1.2f);
    for (int i = 0; i < 48; ++i) {
      glm::vec3 query(unit(random), unit(random), unit(random));
      query[i % 3] = 0.0f;                        // on a principal plane
      if (i % 4 == 0) query[(i + 1) % 3] = 0.0f;  // on an axis
      if (i % 12 == 0) query *= 0.1f;             // near the centre
      INFO("query " << query.x << " " << query.y << " " << query.z);
      const SurfacePoint closest = surface->closestPoint(query);
      CHECK(std::abs(surface->signedDistance(closest.point)) < 2e-6);
      const double distance = glm::distance(glm::dvec3(query), glm::dvec3(closest.point));
      CHECK(distance <= nearestSample(dense, query) + 1e-5);
      CHECK(std::abs(surface->signedDistance(query)) == Approx(distance).margin(1e-5));
    }
  }
}

TEST_CASE("cylinder queries reach the side, the caps and the rims", "[primitives][analytic]") {
  const auto cylinder = makeAnalyticSurface(parsePrimitiveSpec("cylinder:r=1,h=2"));
  auto expect = [&](glm::vec3 query, glm::vec3 point, glm::vec3 normal) {
    INFO("query " << query.x << " " << query.y << " " << query.z);
    const SurfacePoint p = cylinder->closestPoint(query);
    CHECK(glm::distance(p.point, point) < 1e-6f);
    CHECK(glm::distance(p.normal, normal) < 1e-6f);
  };
  expect({3.0f, 0.0f, 0.5f}, {1.0f, 0.0f, 0.5f}, {1.0f, 0.0f, 0.0f});      // side
  expect({0.2f, 0.1f, 4.0f}, {0.2f, 0.1f, 1.0f}, {0.0f, 0.0f, 1.0f});      // top cap
  expect({0.2f, 0.1f, -0.95f}, {0.2f, 0.1f, -1.0f}, {0.0f, 0.0f, -1.0f});  // bottom cap, from inside
  expect({0.0f, 0.9f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f});      // side, from inside
  expect({2.0f, 0.0f, 2.0f}, {1.0f, 0.0f, 1.0f}, glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f)));  // rim
  CHECK(cylinder->signedDistance({2.0f, 0.0f, 2.0f}) == Approx(std::sqrt(2.0f)));
  CHECK(cylinder->signedDistance({0.0f, 0.0f, 0.0f}) == Approx(-1.0f));
  // On the axis: any point of the side ring at that height, or the cap, whichever is nearer.
  const SurfacePoint onAxis = cylinder->closestPoint({0.0f, 0.0f, 0.5f});
  CHECK(glm::distance(onAxis.point, glm::vec3(0.0f, 0.0f, 1.0f)) < 1e-6f);
}

TEST_CASE("box queries reach faces, edges and corners from inside and outside", "[primitives][analytic]") {
  const auto box = makeAnalyticSurface(parsePrimitiveSpec("box:size=2x4x6"));
  SurfacePoint p = box->closestPoint({0.5f, 0.0f, 0.0f});  // inside, nearest the +x face
  CHECK(p.point == glm::vec3(1.0f, 0.0f, 0.0f));
  CHECK(p.normal == glm::vec3(1.0f, 0.0f, 0.0f));
  CHECK(box->signedDistance({0.5f, 0.0f, 0.0f}) == Approx(-0.5f));
  p = box->closestPoint({0.0f, 0.0f, -2.9f});  // inside, nearest the -z face
  CHECK(p.point == glm::vec3(0.0f, 0.0f, -3.0f));
  CHECK(p.normal == glm::vec3(0.0f, 0.0f, -1.0f));
  p = box->closestPoint({3.0f, 4.0f, 0.0f});  // outside, nearest an edge
  CHECK(p.point == glm::vec3(1.0f, 2.0f, 0.0f));
  CHECK(glm::distance(p.normal, glm::normalize(glm::vec3(2.0f, 2.0f, 0.0f))) < 1e-6f);
  p = box->closestPoint({-2.0f, -3.0f, -4.0f});  // outside, nearest a corner
  CHECK(p.point == glm::vec3(-1.0f, -2.0f, -3.0f));
  CHECK(box->signedDistance({-2.0f, -3.0f, -4.0f}) == Approx(std::sqrt(3.0f)));
}

TEST_CASE("capsule queries reach the band and the hemispheres", "[primitives][analytic]") {
  const auto capsule = makeAnalyticSurface(parsePrimitiveSpec("capsule:r=0.5,h=3"));
  SurfacePoint p = capsule->closestPoint({2.0f, 0.0f, 0.3f});
  CHECK(glm::distance(p.point, glm::vec3(0.5f, 0.0f, 0.3f)) < 1e-6f);
  p = capsule->closestPoint({0.0f, 0.0f, 4.0f});
  CHECK(glm::distance(p.point, glm::vec3(0.0f, 0.0f, 1.5f)) < 1e-6f);
  CHECK(p.normal == glm::vec3(0.0f, 0.0f, 1.0f));
  CHECK(capsule->signedDistance({0.0f, 0.0f, 0.0f}) == Approx(-0.5f));
}

TEST_CASE("the templates have no closed form", "[primitives][analytic]") {
  CHECK(makeAnalyticSurface(parsePrimitiveSpec("humanoid")) == nullptr);
  CHECK(makeAnalyticSurface(parsePrimitiveSpec("quadruped")) == nullptr);
}
