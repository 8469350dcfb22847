// Target preparation on small built cases, one per defect a real target has: each must give a
// closed, manifold, genus-0, outward proxy, say what it did in its counts, and keep the data.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <tuple>

#include "core/errors.h"
#include "mesh/mesh_report.h"
#include "primitives/primitives.h"
#include "target/cloud_reconstruction.h"
#include "target/target_preparation.h"
#include "support/test_meshes.h"
#include "target/triangle_soup.h"

using namespace sdm;

namespace {

Mesh sphere(int level, glm::vec3 centre = glm::vec3(0.0f), float radius = 1.0f) {
  Mesh mesh = makePrimitive(parsePrimitiveSpec("sphere:L" + std::to_string(level)));
  for (glm::vec3& p : mesh.positions) p = centre + radius * p;
  mesh.normals.clear();
  return mesh;
}

// Removes the faces around each of `centres` (their one-ring): one hole each.
Mesh withHoles(Mesh mesh, const std::vector<glm::vec3>& centres) {
  std::vector<std::uint32_t> remove;
  for (const glm::vec3& c : centres) {
    std::uint32_t nearest = 0;
    for (std::uint32_t v = 0; v < mesh.positions.size(); ++v)
      if (glm::length(mesh.positions[v] - c) < glm::length(mesh.positions[nearest] - c)) nearest = v;
    remove.push_back(nearest);
  }
  std::erase_if(mesh.triangles, [&](const glm::uvec3& t) {
    return std::any_of(remove.begin(), remove.end(), [&](std::uint32_t v) { return t.x == v || t.y == v || t.z == v; });
  });
  return mesh;
}

Mesh cloudOf(const Mesh& mesh, bool normals) {
  Mesh cloud;
  cloud.positions = mesh.positions;
  if (normals)
    for (const glm::vec3& p : mesh.positions) cloud.normals.push_back(glm::normalize(p));
  return cloud;
}

const PreparationStep* step(const PreparedTarget& t, const std::string& name) {
  const auto it = std::find_if(t.steps.begin(), t.steps.end(), [&](const PreparationStep& s) { return s.name == name; });
  return it == t.steps.end() ? nullptr : &*it;
}

// The contract of every proxy: the template's rules (closed, manifold, one piece, genus 0,
// outward, no degenerate face), judged on its own vertex indices.
void requireGoodProxy(const PreparedTarget& t) {
  Mesh proxy;
  proxy.positions = t.proxy.positions;
  proxy.triangles = t.proxy.triangles;
  const MeshReport report = inspectMesh(proxy, MeshIdentity::ByIndex);
  INFO((report.fittable() ? std::string("fit-able") : report.problems.front().what + ": " + report.problems.front().where));
  REQUIRE(report.fittable());
  REQUIRE(report.genus);
  CHECK(*report.genus == 0);
  CHECK(report.boundaryEdges == 0);
  CHECK(report.components == 1);
  REQUIRE(report.signedVolume);
  CHECK(*report.signedVolume > 0.0);
}

// Every data triangle of a sphere-like target faces away from its centre once prepared.
std::size_t inwardDataTriangles(const PreparedTarget& t, glm::vec3 centre = glm::vec3(0.0f)) {
  std::size_t inward = 0;
  for (const glm::uvec3& f : t.dataTriangles) {
    const glm::vec3 a = t.dataPoints[f.x], b = t.dataPoints[f.y], c = t.dataPoints[f.z];
    inward += glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0f - centre) <= 0.0f;
  }
  return inward;
}

}  // namespace

TEST_CASE("a closed genus-0 target is its own proxy", "[target]") {
  const Mesh mesh = sphere(2);
  const PreparedTarget t = prepareTarget(mesh, "sphere");
  CHECK(t.source == ProxySource::Input);
  CHECK(t.proxyHoldsData);
  CHECK(t.proxy.triangles == mesh.triangles);
  requireGoodProxy(t);
}

TEST_CASE("one hole is closed, and the patch is marked as made, not data", "[target]") {
  const Mesh mesh = withHoles(sphere(3), {{0, 0, 1}});
  const PreparedTarget t = prepareTarget(mesh, "holed");
  requireGoodProxy(t);
  CHECK(t.source == ProxySource::ClosedHoles);
  CHECK(t.proxyHoldsData);
  const PreparationStep* close = step(t, "close_holes");
  REQUIRE(close);
  CHECK(close->counts["holes"] == 1);
  CHECK(close->counts["holes_closed"] == 1);
  CHECK(close->counts["area_added"].get<double>() > 0.0);
  // The proxy holds every data triangle, and exactly the patch's triangles are not data.
  REQUIRE(t.proxyOnData.size() == t.proxy.triangles.size());
  const auto onData = std::size_t(std::count(t.proxyOnData.begin(), t.proxyOnData.end(), std::uint8_t(1)));
  CHECK(onData == mesh.triangles.size());
  CHECK(t.dataTriangles.size() == mesh.triangles.size());
  for (std::size_t f = 0; f < t.proxy.triangles.size(); ++f) {
    if (t.proxyOnData[f]) continue;
    const glm::uvec3 p = t.proxy.triangles[f];
    // A patch over the hole at the north pole stays near it.
    CHECK(t.proxy.positions[p.x].z > 0.8f);
  }
}

TEST_CASE("two holes are both closed", "[target]") {
  const PreparedTarget t = prepareTarget(withHoles(sphere(3), {{0, 0, 1}, {0, 0, -1}}), "holed twice");
  requireGoodProxy(t);
  const PreparationStep* close = step(t, "close_holes");
  REQUIRE(close);
  CHECK(close->counts["holes"] == 2);
  CHECK(close->counts["holes_closed"] == 2);
}

TEST_CASE("a one-sided patch (a hemisphere) is closed across its open side", "[target]") {
  Mesh mesh = sphere(3);
  std::erase_if(mesh.triangles, [&](const glm::uvec3& t) {
    return mesh.positions[t.x].z + mesh.positions[t.y].z + mesh.positions[t.z].z < 0.0f;
  });
  const PreparedTarget t = prepareTarget(mesh, "hemisphere");
  requireGoodProxy(t);
  CHECK(t.source == ProxySource::ClosedHoles);
  CHECK(step(t, "close_holes")->counts["holes"] == 1);
  CHECK(inwardDataTriangles(t) == 0);
}

TEST_CASE("a degenerate face is dropped and counted", "[target]") {
  Mesh mesh = sphere(2);
  const glm::uvec3 first = mesh.triangles[0];
  mesh.positions.push_back(0.5f * (mesh.positions[first.x] + mesh.positions[first.y]));  // on an edge
  mesh.triangles.push_back({first.x, first.y, std::uint32_t(mesh.positions.size() - 1)});
  const PreparedTarget t = prepareTarget(mesh, "degenerate");
  requireGoodProxy(t);
  CHECK(step(t, "finite")->counts["degenerate_triangles"] == 1);
  CHECK(t.proxy.triangles.size() == mesh.triangles.size() - 1);
}

TEST_CASE("non-finite vertices and the faces that use them are dropped and counted", "[target]") {
  Mesh mesh = withHoles(sphere(3), {{0, 0, 1}});
  mesh.positions.push_back(glm::vec3(std::numeric_limits<float>::quiet_NaN()));
  mesh.triangles.push_back({0, 1, std::uint32_t(mesh.positions.size() - 1)});
  const PreparedTarget t = prepareTarget(mesh, "nan");
  requireGoodProxy(t);
  CHECK(step(t, "finite")->counts["non_finite_points"] == 1);
  CHECK(step(t, "finite")->counts["non_finite_triangles"] == 1);
}

TEST_CASE("a mixed orientation is made consistent and outward, data included", "[target]") {
  Mesh mesh = sphere(3);
  for (std::size_t f = 0; f < mesh.triangles.size(); f += 2) std::swap(mesh.triangles[f].y, mesh.triangles[f].z);
  const PreparedTarget t = prepareTarget(mesh, "mixed");
  requireGoodProxy(t);
  CHECK(t.source == ProxySource::ClosedHoles);
  CHECK(step(t, "repair")->counts["orientable"] == true);
  CHECK(inwardDataTriangles(t) == 0);
}

TEST_CASE("an inward target is turned outward", "[target]") {
  Mesh mesh = sphere(2);
  for (glm::uvec3& f : mesh.triangles) std::swap(f.y, f.z);
  const PreparedTarget t = prepareTarget(mesh, "inward");
  requireGoodProxy(t);
  CHECK(step(t, "close_holes")->counts["turned_outward"] == 1);
  CHECK(inwardDataTriangles(t) == 0);
}

TEST_CASE("a non-manifold edge (a fin on the surface) is split off and dropped from the proxy, kept as data", "[target]") {
  Mesh mesh = sphere(3);
  const glm::uvec3 first = mesh.triangles[0];
  const glm::vec3 a = mesh.positions[first.x], b = mesh.positions[first.y];
  mesh.positions.push_back(0.5f * (a + b) * 1.05f);  // a third face on edge a-b, sticking out a little
  mesh.triangles.push_back({first.x, first.y, std::uint32_t(mesh.positions.size() - 1)});
  REQUIRE(inspectMesh(mesh).nonManifoldEdges == 1);
  const PreparedTarget t = prepareTarget(mesh, "fin");
  requireGoodProxy(t);
  CHECK(step(t, "repair")->counts["points_split"].get<std::size_t>() > 0);
  CHECK(t.dataTriangles.size() == mesh.triangles.size());
}

TEST_CASE("a small second piece is left out of the proxy and counted; it stays data", "[target]") {
  Mesh mesh = sphere(3);
  const Mesh pebble = sphere(1, {3.0f, 0.0f, 0.0f}, 0.05f);
  const std::uint32_t offset = std::uint32_t(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), pebble.positions.begin(), pebble.positions.end());
  for (const glm::uvec3& f : pebble.triangles) mesh.triangles.push_back(f + offset);
  const PreparedTarget t = prepareTarget(mesh, "two pieces");
  requireGoodProxy(t);
  CHECK(t.source == ProxySource::ClosedHoles);
  CHECK_FALSE(t.proxyHoldsData);
  const PreparationStep* close = step(t, "close_holes");
  CHECK(close->counts["components"] == 2);
  CHECK(close->counts["components_dropped"] == 1);
  CHECK(close->counts["area_dropped_share"].get<double>() < 0.01);
  CHECK(t.dataTriangles.size() == mesh.triangles.size());
}

Mesh twoSpheres(float centre) {
  Mesh mesh = sphere(3, {-centre, 0.0f, 0.0f});
  const Mesh other = sphere(3, {centre, 0.0f, 0.0f});
  const std::uint32_t offset = std::uint32_t(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), other.positions.begin(), other.positions.end());
  for (const glm::uvec3& f : other.triangles) mesh.triangles.push_back(f + offset);
  return mesh;
}

TEST_CASE("two pieces apart are joined by a tube into one genus-0 proxy that holds both", "[target]") {
  const Mesh mesh = twoSpheres(1.1f);  // 0.2 apart
  const PreparedTarget t = prepareTarget(mesh, "two spheres apart");
  requireGoodProxy(t);
  CHECK(t.source == ProxySource::ClosedHoles);
  const PreparationStep* close = step(t, "close_holes");
  CHECK(close->counts["components"] == 2);
  CHECK(close->counts["bridges"] == 1);
  CHECK(close->counts["longest_bridge"].get<double>() < 0.3);
  // Every data triangle but the two the tube replaces is in the proxy; the tube's six are not data.
  const auto onData = std::size_t(std::count(t.proxyOnData.begin(), t.proxyOnData.end(), std::uint8_t(1)));
  CHECK(onData == mesh.triangles.size() - 2);
  CHECK(t.proxy.triangles.size() == mesh.triangles.size() + 4);
}

TEST_CASE("two pieces that overlap are wrapped together into one genus-0 proxy", "[target]") {
  const PreparedTarget t = prepareTarget(twoSpheres(0.8f), "two spheres overlapping");
  requireGoodProxy(t);
  CHECK(t.source == ProxySource::Wrapped);
  CHECK(t.snapReach > 0.0);
  // The wrap goes around both: each sphere's far pole is near it.
  float nearLeft = 1e9f, nearRight = 1e9f;
  for (const glm::vec3& p : t.proxy.positions)
    nearLeft = std::min(nearLeft, glm::length(p - glm::vec3(-1.8f, 0, 0))), nearRight = std::min(nearRight, glm::length(p - glm::vec3(1.8f, 0, 0)));
  CHECK(nearLeft < 0.1f);
  CHECK(nearRight < 0.1f);
}

TEST_CASE("a handle is cut: a torus becomes genus 0 and keeps all its data triangles", "[target]") {
  const Mesh torus = test::torus(24, 12);  // tube radius 0.35
  REQUIRE(inspectMesh(torus).genus == 1);
  const PreparedTarget t = prepareTarget(torus, "torus");
  requireGoodProxy(t);
  CHECK(t.source == ProxySource::CutHandles);
  const PreparationStep* cut = step(t, "cut_handles");
  REQUIRE(cut);
  CHECK(cut->counts["cuts"] == 1);
  // The shortest cycle around the handle is around the tube (2 pi 0.35 = 2.2, less as a
  // polygon), not around the hole (2 pi 0.65 at least).
  CHECK(cut->counts["longest_cut"].get<double>() < 2.3);
  const auto onData = std::size_t(std::count(t.proxyOnData.begin(), t.proxyOnData.end(), std::uint8_t(1)));
  CHECK(onData == torus.triangles.size());
}

TEST_CASE("a point cloud with normals is reconstructed; its normals stay outward", "[target]") {
  const PreparedTarget t = prepareTarget(cloudOf(sphere(4), true), "cloud with normals");
  requireGoodProxy(t);
  CHECK(t.source == ProxySource::Reconstructed);
  CHECK(t.isPointCloud());
  CHECK(step(t, "estimate_normals") == nullptr);
  REQUIRE(t.dataNormals.size() == t.dataPoints.size());
  for (std::size_t i = 0; i < t.dataPoints.size(); ++i) CHECK(glm::dot(t.dataNormals[i], t.dataPoints[i]) > 0.9f);
  // The Poisson surface of a unit sphere's points lies near the unit sphere.
  for (const glm::vec3& p : t.proxy.positions) CHECK(std::abs(glm::length(p) - 1.0f) < 0.05f);
}

TEST_CASE("a point cloud without normals gets them estimated and oriented outward", "[target]") {
  const PreparedTarget t = prepareTarget(cloudOf(sphere(4), false), "cloud without normals");
  requireGoodProxy(t);
  CHECK(t.source == ProxySource::Reconstructed);
  const PreparationStep* normals = step(t, "estimate_normals");
  REQUIRE(normals);
  CHECK(normals->counts["pieces"] == 1);
  CHECK(normals->counts["outside_largest_piece"] == 0);
  for (std::size_t i = 0; i < t.dataPoints.size(); ++i) CHECK(glm::dot(t.dataNormals[i], t.dataPoints[i]) > 0.9f);
}

TEST_CASE("every piece of a cloud gets its normals oriented, from its own highest point", "[target]") {
  // Two spheres far apart: the spanning tree from the highest point reaches only one of them.
  const Mesh one = sphere(3);
  std::vector<glm::vec3> points = one.positions;
  const glm::vec3 offset(10.0f, 0.0f, -3.0f);
  for (const glm::vec3& p : one.positions) points.push_back(0.5f * p + offset);
  const EstimatedNormals estimated = estimateNormals(points);
  REQUIRE(estimated.pieces.size() == 2);
  CHECK(estimated.pieces[0] == one.positions.size());
  CHECK(estimated.outsideLargestPiece() == one.positions.size());
  std::size_t inward = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::vec3 centre = i < one.positions.size() ? glm::vec3(0.0f) : offset;
    inward += glm::dot(estimated.normals[i], points[i] - centre) < 0.0f;
  }
  CHECK(inward == 0);
}

TEST_CASE("a cloud's proxy is the same whatever the heap's layout", "[target]") {
  // CGAL orders some of its handles by address; the preparation must not depend on where the
  // allocator happens to place them (another backend, another run lays the heap out differently).
  const Mesh cloud = cloudOf(sphere(4), false);
  const PreparedTarget first = prepareTarget(cloud, "cloud");
  for (std::size_t layout = 1; layout <= 4; ++layout) {
    std::vector<std::unique_ptr<char[]>> kept;  // blocks of scattered sizes, a third freed again
    for (std::size_t i = 0; i < 2000; ++i) {
      auto block = std::make_unique<char[]>(16 + (i * 7919 * layout) % (layout * 30000));
      if ((i + layout) % 3 != 0) kept.push_back(std::move(block));
    }
    const PreparedTarget again = prepareTarget(cloud, "cloud");
    INFO("heap layout " << layout);
    REQUIRE(again.proxy.positions.size() == first.proxy.positions.size());
    CHECK(again.proxy.positions == first.proxy.positions);
    CHECK(again.proxy.triangles == first.proxy.triangles);
  }
}

TEST_CASE("outliers of a cloud are left out of the data and counted", "[target]") {
  Mesh cloud = cloudOf(sphere(4), false);
  const std::size_t clean = cloud.positions.size();
  for (int i = 0; i < 20; ++i) cloud.positions.push_back({3.0f + 0.1f * float(i), -2.5f, 2.7f - 0.2f * float(i)});
  const PreparedTarget t = prepareTarget(cloud, "cloud with outliers");
  requireGoodProxy(t);
  const PreparationStep* sample = step(t, "sample_outliers");
  REQUIRE(sample);
  CHECK(sample->counts["outliers"] == 20);
  CHECK(t.dataPoints.size() == clean);
}

TEST_CASE("targets with nothing to fit are refused in one line", "[target]") {
  auto refusal = [](const Mesh& mesh) {
    try {
      prepareTarget(mesh, "bad.ply");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(refusal(Mesh{}) == "bad.ply: has no finite point (nothing to fit)");
  Mesh nan;
  nan.positions.assign(10, glm::vec3(std::numeric_limits<float>::quiet_NaN()));
  CHECK(refusal(nan) == "bad.ply: has no finite point (nothing to fit)");
  Mesh few;
  few.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  CHECK(refusal(few) == "bad.ply: has only 3 distinct finite points; a target needs at least 4 (nothing to fit)");
  Mesh line;
  for (int i = 0; i < 10; ++i) line.positions.push_back({float(i), 2.0f * float(i), -float(i)});
  CHECK(refusal(line) == "bad.ply: has all its points on one line (nothing to fit)");
  Mesh point;
  point.positions.assign(10, glm::vec3(1.0f));
  CHECK(refusal(point) == "bad.ply: has only 1 distinct finite point; a target needs at least 4 (nothing to fit)");
}

namespace {

// An aerial scan's points without normals: ground on a 0.5 grid over [-10, 10]^2 and a flat roof
// 3 above it over [-3, 3]^2, with no ground seen under the roof and no wall sampled: the roof's
// points have no neighbours on the ground.
Mesh aerialScan() {
  Mesh cloud;
  for (int j = -20; j <= 20; ++j)
    for (int i = -20; i <= 20; ++i) {
      const float x = 0.5f * float(i), y = 0.5f * float(j);
      const bool underRoof = std::abs(x) <= 3.0f && std::abs(y) <= 3.0f;
      cloud.positions.push_back({x, y, underRoof ? 3.0f : 0.0f});
    }
  return cloud;
}

}  // namespace

TEST_CASE("a cloud seen from above is closed as a slab under its own points", "[target]") {
  const Mesh cloud = aerialScan();
  const PreparedTarget t = prepareTarget(cloud, "aerial scan");
  requireGoodProxy(t);
  CHECK(t.source == ProxySource::HeightField);
  const PreparationStep* normals = step(t, "estimate_normals");
  REQUIRE(normals);
  CHECK(normals->counts["pieces"].get<int>() >= 2);
  const PreparationStep* field = step(t, "height_field");
  REQUIRE(field);
  CHECK(field->counts["accepted"] == true);
  CHECK(field->counts["along_up_share"].get<double>() > 0.95);
  // Every point is a vertex of the proxy, and the slab lies under them (the file's +z is up).
  std::vector<glm::vec3> vertices = t.proxy.positions;
  auto before = [](const glm::vec3& a, const glm::vec3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
  std::sort(vertices.begin(), vertices.end(), before);
  std::size_t found = 0;
  for (const glm::vec3& p : cloud.positions) found += std::binary_search(vertices.begin(), vertices.end(), p, before);
  CHECK(found == cloud.positions.size());
  float lowest = 1e9f, highest = -1e9f;
  for (const glm::vec3& p : t.proxy.positions) lowest = std::min(lowest, p.z), highest = std::max(highest, p.z);
  CHECK(highest == 3.0f);
  CHECK(lowest < 0.0f);
  // The roof and the ground are data; the triangles from the roof's edge down to the ground bridge
  // the unseen wall, and the skirts and bottom are the slab's own.
  REQUIRE(t.proxyOnData.size() == t.proxy.triangles.size());
  std::size_t onRoofOrGround = 0, bridging = 0;
  for (std::size_t f = 0; f < t.proxy.triangles.size(); ++f) {
    const glm::uvec3 tri = t.proxy.triangles[f];
    const float z[3] = {t.proxy.positions[tri.x].z, t.proxy.positions[tri.y].z, t.proxy.positions[tri.z].z};
    const bool level = (z[0] == z[1] && z[1] == z[2]) && (z[0] == 0.0f || z[0] == 3.0f);
    const bool wall = std::min({z[0], z[1], z[2]}) == 0.0f && std::max({z[0], z[1], z[2]}) == 3.0f;
    onRoofOrGround += level, bridging += wall;
    CHECK(int(t.proxyOnData[f]) == int(level));
  }
  CHECK(onRoofOrGround > 0);
  CHECK(bridging > 0);
}

TEST_CASE("a cloud of closed pieces is not taken for a height field", "[target]") {
  const PreparedTarget t = prepareTarget(cloudOf(twoSpheres(3.0f), false), "two spheres apart");
  requireGoodProxy(t);
  const PreparationStep* field = step(t, "height_field");
  REQUIRE(field);
  CHECK(field->counts["accepted"] == false);
  CHECK(field->counts["along_up_share"].get<double>() < 0.5);
  CHECK(t.source == ProxySource::Wrapped);
}
