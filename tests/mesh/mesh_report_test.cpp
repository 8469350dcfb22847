// Validation: each kind of bad mesh is named by its first problem; good meshes are fit-able.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "mesh/mesh_report.h"
#include "support/test_meshes.h"

using namespace sdm;

namespace {
std::string firstWhat(const MeshReport& report) { return report.problems.empty() ? "" : report.problems.front().what; }
}  // namespace

TEST_CASE("closed genus-0 meshes are fit-able", "[mesh][report]") {
  for (const Mesh& mesh : {test::tetrahedron(), test::octahedron()}) {
    const MeshReport report = inspectMesh(mesh);
    CHECK(report.fittable());
    CHECK(report.components == 1);
    CHECK(report.boundaryEdges == 0);
    CHECK(report.eulerCharacteristic == 2);
    REQUIRE(report.genus);
    CHECK(*report.genus == 0);
    REQUIRE(report.signedVolume);
    CHECK(*report.signedVolume > 0);
  }
}

TEST_CASE("an open mesh is refused for its boundary", "[mesh][report]") {
  Mesh mesh = test::octahedron();
  mesh.triangles.pop_back();
  const MeshReport report = inspectMesh(mesh);
  CHECK_FALSE(report.fittable());
  CHECK(report.boundaryEdges == 3);
  CHECK(firstWhat(report) == "open mesh: boundary edges");
  CHECK_THAT(firstProblemLine(report, "m.off"), Catch::StartsWith("m.off: open mesh: boundary edges (vertices "));
}

TEST_CASE("three faces on one edge are a non-manifold edge", "[mesh][report]") {
  Mesh mesh = test::tetrahedron();
  mesh.positions.emplace_back(0.0f, 0.0f, 3.0f);
  mesh.triangles.emplace_back(0u, 1u, 4u);  // edge 0-1 now has three faces
  const MeshReport report = inspectMesh(mesh);
  CHECK(report.nonManifoldEdges == 1);
  CHECK(firstWhat(report) == "non-manifold edge");
  CHECK_THAT(report.problems.front().where, Catch::Contains("shared by 3 faces"));
}

TEST_CASE("two tetrahedra sharing one vertex make a non-manifold vertex", "[mesh][report]") {
  Mesh mesh = test::tetrahedron();
  const Mesh other = test::tetrahedron();
  const glm::vec3 shift = mesh.positions[0] - (-other.positions[0]);
  for (const glm::vec3& p : other.positions) mesh.positions.push_back(-p + shift);
  // Mirrored copy, re-wound to stay outward, glued at vertex 0.
  for (glm::uvec3 t : other.triangles) {
    glm::uvec3 u{t.x + 4, t.z + 4, t.y + 4};
    for (int k = 0; k < 3; ++k)
      if (u[k] == 4) u[k] = 0;
    mesh.triangles.push_back(u);
  }
  const MeshReport report = inspectMesh(mesh);
  CHECK(report.nonManifoldVertices == 1);
  CHECK(firstWhat(report) == "non-manifold vertex");
}

TEST_CASE("two separate pieces are refused", "[mesh][report]") {
  Mesh mesh = test::tetrahedron();
  for (glm::vec3 p : test::tetrahedron().positions) mesh.positions.push_back(p + glm::vec3(5.0f, 0.0f, 0.0f));
  for (glm::uvec3 t : test::tetrahedron().triangles) mesh.triangles.push_back(t + 4u);
  const MeshReport report = inspectMesh(mesh);
  CHECK(report.components == 2);
  CHECK(firstWhat(report) == "more than one component");
}

TEST_CASE("a torus is genus 1", "[mesh][report]") {
  const MeshReport report = inspectMesh(test::torus());
  CHECK(report.eulerCharacteristic == 0);
  REQUIRE(report.genus);
  CHECK(*report.genus == 1);
  CHECK(firstWhat(report) == "not genus 0");
}

TEST_CASE("degenerate faces are counted and refused", "[mesh][report]") {
  Mesh mesh = test::octahedron();
  mesh.positions[4] = glm::vec3(0.5f, 0.5f, 0.0f);  // apex onto edge 0-2: face (0, 2, 4) has no area
  const MeshReport flat = inspectMesh(mesh);
  CHECK(flat.degenerateFaces == 1);
  Mesh repeated = test::octahedron();
  repeated.triangles[0] = {0, 0, 4};
  const MeshReport report = inspectMesh(repeated);
  CHECK(report.degenerateFaces == 1);
  CHECK(firstWhat(report) == "degenerate faces");
  CHECK_THAT(report.problems.front().where, Catch::Contains("face 0"));
}

TEST_CASE("NaN and Inf coordinates are reported first", "[mesh][report]") {
  Mesh mesh = test::octahedron();
  mesh.positions[2].y = std::numeric_limits<float>::quiet_NaN();
  mesh.positions[3].x = std::numeric_limits<float>::infinity();
  const MeshReport report = inspectMesh(mesh);
  CHECK(report.nonFiniteCoordinates == 2);
  CHECK(firstWhat(report) == "non-finite coordinates");
  CHECK_THAT(report.problems.front().where, Catch::Contains("vertex 2"));
}

TEST_CASE("inward-wound meshes are refused", "[mesh][report]") {
  Mesh mesh = test::octahedron();
  for (glm::uvec3& t : mesh.triangles) std::swap(t.y, t.z);
  const MeshReport report = inspectMesh(mesh);
  CHECK(firstWhat(report) == "faces point inward");
}

TEST_CASE("inconsistent orientation is found", "[mesh][report]") {
  Mesh mesh = test::octahedron();
  std::swap(mesh.triangles[0].y, mesh.triangles[0].z);
  const MeshReport report = inspectMesh(mesh);
  CHECK(report.inconsistentEdges == 3);
  CHECK(firstWhat(report) == "inconsistent face orientation");
}

TEST_CASE("split seam vertices are welded for topology", "[mesh][report]") {
  Mesh mesh = test::octahedron();
  mesh.positions.push_back(mesh.positions[0]);  // a UV-seam copy of vertex 0
  mesh.triangles[0].x = 6;
  const MeshReport report = inspectMesh(mesh);
  CHECK(report.fittable());
  CHECK(report.duplicateVertices == 1);
  CHECK(report.vertices == 7);
}
