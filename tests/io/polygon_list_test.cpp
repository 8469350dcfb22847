// Polygons: the triangulation every reader uses (n - 2 triangles that tile a convex polygon,
// without the slivers of a fan), the check that lets writers give polygons back, and the refusal
// of a polygon that winds over itself.
#include "io/polygon_list.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <map>
#include <numeric>
#include <sstream>

#include "io/io_test_helpers.h"
#include "io/mesh_io.h"
#include "io/obj_io.h"

using namespace sdm;
using namespace sdm::test;

namespace {

std::vector<std::uint32_t> iota(std::size_t n) {
  std::vector<std::uint32_t> corners(n);
  std::iota(corners.begin(), corners.end(), 0u);
  return corners;
}

// The corners of a regular n-gon on the unit circle in the plane z = 0.
std::vector<glm::vec3> circle3(std::size_t n) {
  std::vector<glm::vec3> points(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double angle = 2.0 * M_PI * double(i) / double(n);
    points[i] = {float(std::cos(angle)), float(std::sin(angle)), 0.0f};
  }
  return points;
}

std::vector<glm::uvec3> triangulate(const std::vector<std::uint32_t>& polygon,
                                    const std::vector<glm::vec3>& positions) {
  std::vector<glm::uvec3> triangles;
  appendPolygonTriangles(polygon, positions, triangles);
  return triangles;
}

std::vector<glm::uvec3> triangulate(const std::vector<std::uint32_t>& polygon) {
  return triangulate(polygon, circle3(*std::max_element(polygon.begin(), polygon.end()) + 1));
}

// The corners of a regular n-gon on the unit circle.
std::vector<glm::dvec2> circle(std::size_t n) {
  std::vector<glm::dvec2> points(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double angle = 2.0 * M_PI * double(i) / double(n);
    points[i] = {std::cos(angle), std::sin(angle)};
  }
  return points;
}

double signedArea(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

double boundingBoxArea(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const double width = std::max({a.x, b.x, c.x}) - std::min({a.x, b.x, c.x});
  const double height = std::max({a.y, b.y, c.y}) - std::min({a.y, b.y, c.y});
  return width * height;
}

}  // namespace

TEST_CASE("polygons: triangles and quads are triangulated as a fan", "[io][polygon]") {
  CHECK(triangulate({7, 8, 9}) == std::vector<glm::uvec3>{{7, 8, 9}});
  CHECK(triangulate({7, 8, 9, 10}) == std::vector<glm::uvec3>{{7, 8, 9}, {7, 9, 10}});
  CHECK(triangulate({7, 8}).empty());
}

TEST_CASE("polygons: a convex polygon is tiled by n - 2 triangles without slivers", "[io][polygon]") {
  for (const std::size_t n : {5u, 6u, 17u, 64u, 1000u, 4097u}) {
    INFO("n = " << n);
    const auto points = circle(n);
    const auto triangles = triangulate(iota(n));
    REQUIRE(triangles.size() == n - 2);

    // Every triangle keeps the polygon's orientation, and their areas add up to the polygon's:
    // with no triangle inverted, they tile it.
    double polygonArea = 0.0, sum = 0.0, boxes = 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i) polygonArea += signedArea(points[0], points[i], points[i + 1]);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edgeUses;
    for (const glm::uvec3& t : triangles) {
      CHECK(t.x < t.y);
      CHECK(t.y < t.z);
      const double area = signedArea(points[t.x], points[t.y], points[t.z]);
      CHECK(area > 0.0);
      sum += area;
      boxes += boundingBoxArea(points[t.x], points[t.y], points[t.z]);
      for (int k = 0; k < 3; ++k) ++edgeUses[std::minmax(t[k], t[(k + 1) % 3])];
    }
    CHECK(sum == Approx(polygonArea).epsilon(1e-9));
    // Each side of the polygon belongs to one triangle, each diagonal to two.
    for (std::uint32_t i = 0; i < n; ++i) CHECK(edgeUses[std::minmax(i, std::uint32_t((i + 1) % n))] == 1);
    CHECK(edgeUses.size() == n + (n - 3));
    // A fan's triangles each span much of the polygon: their bounding boxes add up to about n/6
    // times the polygon's box (2 x 2), which is what a rasterizer scans. Halving keeps the sum
    // under 3 boxes whatever n is (2.8 from n = 1000 on).
    CHECK(boxes < 3.0 * 4.0);
  }
}

TEST_CASE("polygons: writers recognise the triangulation, and only it", "[io][polygon]") {
  PolygonList polygons;
  polygons.add(iota(3));
  polygons.add(iota(4));
  polygons.add(iota(9));
  std::vector<glm::uvec3> triangles;
  appendPolygonTriangles(polygons, circle3(9), triangles);
  CHECK(triangles.size() == 1 + 2 + 7);

  CHECK(isTriangulationOf(triangles, polygons, circle3(9)));

  std::vector<glm::uvec3> fan;
  for (const auto& polygon : {iota(3), iota(4), iota(9)})
    for (std::uint32_t i = 1; i + 1 < polygon.size(); ++i) fan.emplace_back(0, i, i + 1);
  CHECK_FALSE(isTriangulationOf(fan, polygons, circle3(9)));
  triangles.pop_back();
  CHECK_FALSE(isTriangulationOf(triangles, polygons, circle3(9)));
}

namespace {

// Signed area of each triangle in the plane z = 0, and their sum.
std::pair<double, double> smallestAndTotalArea(const std::vector<glm::uvec3>& triangles, const std::vector<glm::vec3>& p) {
  double smallest = 1e300, total = 0.0;
  for (const glm::uvec3& t : triangles) {
    const double area = signedArea({p[t.x].x, p[t.x].y}, {p[t.y].x, p[t.y].y}, {p[t.z].x, p[t.z].y});
    smallest = std::min(smallest, area);
    total += area;
  }
  return {smallest, total};
}

}  // namespace

TEST_CASE("polygons: a polygon that is not convex is tiled without covering its notches", "[io][polygon]") {
  // An L (area 3) and a dart whose reflex corner is corner 1 (area 1): halving would cover the
  // notch and turn a triangle over.
  const std::vector<glm::vec3> ell = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  const std::vector<glm::vec3> dart = {{2, 0, 0}, {0.5f, 0.5f, 0}, {0, 2, 0}, {0, 0, 0}};
  for (const auto& [shape, area] : {std::pair(ell, 3.0), std::pair(dart, 1.0)}) {
    for (std::uint32_t rotation = 0; rotation < shape.size(); ++rotation) {
      INFO("corners " << shape.size() << ", starting at corner " << rotation);
      std::vector<std::uint32_t> polygon(shape.size());
      for (std::uint32_t i = 0; i < shape.size(); ++i) polygon[i] = (i + rotation) % shape.size();
      const auto triangles = triangulate(polygon, shape);
      REQUIRE(triangles.size() == shape.size() - 2);
      const auto [smallest, total] = smallestAndTotalArea(triangles, shape);
      CHECK(smallest > 0.0);
      CHECK(total == Approx(area));
      PolygonList polygons;
      polygons.add(polygon);
      CHECK(isTriangulationOf(triangles, polygons, shape));
    }
  }
  // The same L standing in the plane x = 1, seen from -x: the Newell normal finds its plane.
  std::vector<glm::vec3> standing;
  for (const glm::vec3& p : ell) standing.emplace_back(1.0f, p.y, p.x);
  const auto triangles = triangulate(iota(6), standing);
  double total = 0.0;
  for (const glm::uvec3& t : triangles) {
    const glm::dvec3 a(standing[t.x]), b(standing[t.y]), c(standing[t.z]);
    const double area = 0.5 * glm::cross(b - a, c - a).x;
    CHECK(area < 0.0);  // the corners run clockwise seen from +x
    total += area;
  }
  CHECK(total == Approx(-3.0));
}

TEST_CASE("polygons: a polygon that crosses itself keeps the halving", "[io][polygon]") {
  const std::vector<glm::vec3> bowtie = {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}};
  CHECK(triangulate(iota(4), bowtie) == std::vector<glm::uvec3>{{0, 1, 2}, {0, 2, 3}});
}

TEST_CASE("polygons: an OFF solid with L-shaped faces reads as a surface that does not overlap itself, and "
          "writes its faces back", "[io][polygon]") {
  // An L-shaped prism: its top and bottom are L hexagons.
  const std::string off =
      "OFF\n12 8 0\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n0 0 1\n2 0 1\n2 1 1\n1 1 1\n1 2 1\n0 2 1\n"
      "6 5 4 3 2 1 0\n6 6 7 8 9 10 11\n4 0 1 7 6\n4 1 2 8 7\n4 2 3 9 8\n4 3 4 10 9\n4 4 5 11 10\n4 5 0 6 11\n";
  const auto dir = scratchDir("polygon-off");
  const Mesh mesh = readMesh(writeScratchFile(dir, "ell.off", off));
  REQUIRE(mesh.faceCount() == 2 * 4 + 6 * 2);
  double volume = 0.0;  // of a closed surface: 3 when no triangle covers a notch
  for (const glm::uvec3& t : mesh.triangles)
    volume += glm::dot(glm::dvec3(mesh.positions[t.x]), glm::cross(glm::dvec3(mesh.positions[t.y]), glm::dvec3(mesh.positions[t.z]))) / 6.0;
  CHECK(volume == Approx(3.0));
  const auto written = dir / "ell-out.off";
  writeMesh(mesh, written);
  CHECK(readFile(written).find("\n6 5 4 3 2 1 0\n") != std::string::npos);
  CHECK(readMesh(written).triangles == mesh.triangles);

  // Corner 3 moved out to (2, 2): the bottom is a convex square now, which a reader would halve,
  // so the writer gives triangles and the face list still reads back as it is.
  Mesh moved = mesh;
  moved.positions[3] = {2.0f, 2.0f, 0.0f};
  const auto movedPath = dir / "moved.off";
  writeMesh(moved, movedPath);
  CHECK(readFile(movedPath).find("\n6 5 4 3 2 1 0\n") == std::string::npos);
  CHECK(readMesh(movedPath).triangles == moved.triangles);
}

TEST_CASE("polygons: a polygon that comes back to a vertex is found", "[io][polygon]") {
  std::vector<std::uint32_t> scratch;
  CHECK_FALSE(revisitedVertex(std::vector<std::uint32_t>{1, 2, 3, 4, 5}, scratch));
  CHECK_FALSE(revisitedVertex(std::vector<std::uint32_t>{1, 1, 2}, scratch));     // a triangle: degenerate
  CHECK_FALSE(revisitedVertex(std::vector<std::uint32_t>{1, 2, 3, 3}, scratch));  // a triangle as a quad
  CHECK_FALSE(revisitedVertex(std::vector<std::uint32_t>{1, 2, 3, 1}, scratch));  // the closing edge repeated
  CHECK_FALSE(revisitedVertex(std::vector<std::uint32_t>{5, 5, 1, 2, 5}, scratch));
  CHECK(revisitedVertex(std::vector<std::uint32_t>{1, 2, 1, 3}, scratch) == 1u);
  CHECK(revisitedVertex(std::vector<std::uint32_t>{4, 9, 7, 4, 8, 9}, scratch) == 4u);
}

TEST_CASE("polygons: an OBJ face of 200,000 corners reads, and is written back as one face",
          "[io][polygon]") {
  // Triangulating a polygon is linear: one of this size would take minutes in O(n^2).
  constexpr std::size_t n = 200000;
  std::string text;
  const auto points = circle(n);
  for (const glm::dvec2& p : points) text += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " 0\n";
  text += "f";
  for (std::size_t i = 1; i <= n; ++i) text.append(" ").append(std::to_string(i));
  text += "\n";
  const auto dir = scratchDir("polygon-obj");
  const Mesh mesh = readMesh(writeScratchFile(dir, "disc.obj", text));
  CHECK(mesh.vertexCount() == n);
  CHECK(mesh.faceCount() == n - 2);
  std::ostringstream out;
  writeObj(mesh, out);
  CHECK(out.str().find("\nf 1 2 3 4 5 ") != std::string::npos);  // the polygon as written, not triangles
}

TEST_CASE("polygons: readers refuse a polygon that winds over itself", "[io][polygon][errors]") {
  // 30,000 corners over 3 vertices in 60 KB: thousands of copies of one triangle to draw.
  std::string corners;
  for (int i = 0; i < 30000; ++i) corners.append(" ").append(std::to_string(i % 3));
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
  for (int i = 0; i < 30000; ++i) obj.append(" ").append(std::to_string(i % 3 + 1));
  const auto dir = scratchDir("polygon-refused");
  CHECK_THAT(inputErrorOf([&] { readMesh(writeScratchFile(dir, "wound.obj", obj + "\n")); }),
             Catch::EndsWith(
                 "wound.obj: face 0 comes back to vertex 1 after leaving it; a polygon's corners must be "
                 "distinct (line 4)"));
  CHECK_THAT(inputErrorOf([&] {
               readMesh(writeScratchFile(dir, "wound.off",
                                         "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n30000" + corners + "\n"));
             }),
             Catch::Contains("face 0 comes back to vertex 0 after leaving it"));
  CHECK_THAT(inputErrorOf([&] {
               readMesh(writeScratchFile(
                   dir, "wound.ply",
                   "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                   "property float z\nelement face 1\nproperty list ushort int vertex_indices\n"
                   "end_header\n0 0 0\n1 0 0\n0 1 0\n30000" +
                       corners + "\n"));
             }),
             Catch::Contains("face 0 comes back to vertex 0 after leaving it"));
  CHECK_THAT(inputErrorOf([&] {
               readMesh(writeScratchFile(
                   dir, "wound.stl",
                   "solid w\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                   "vertex 0 1 0\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
                   "endsolid w\n"));
             }),
             Catch::Contains("the facet comes back to a corner after leaving it"));
}
