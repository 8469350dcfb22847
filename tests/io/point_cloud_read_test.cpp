// Targets come as point clouds and as strips too: an OBJ of `v` lines only, a glTF POINTS
// primitive and a PLY of tristrips are read as what they are.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "io/io_test_helpers.h"
#include "io/mesh_io.h"

using namespace sdm;
using namespace sdm::test;

TEST_CASE("an OBJ of vertices only reads as a point cloud", "[io][cloud]") {
  const auto dir = scratchDir("cloud-obj");
  const auto path = writeScratchFile(dir, "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 1\n");
  const Mesh mesh = readMesh(path);
  CHECK(mesh.vertexCount() == 5);
  CHECK(mesh.triangles.empty());
  CHECK(mesh.positions[4] == glm::vec3(1.0f));
}

TEST_CASE("a glTF POINTS primitive reads back as a point cloud, normals included", "[io][cloud]") {
  const auto dir = scratchDir("cloud-gltf");
  Mesh cloud;
  cloud.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  cloud.normals = {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.6f, 0.8f, 0}};
  for (const char* name : {"points.glb", "points.gltf"}) {
    const auto path = dir / name;
    writeMesh(cloud, path);
    const Mesh read = readMesh(path);
    CHECK(read.triangles.empty());
    CHECK(read.positions == cloud.positions);
    CHECK(read.normals == cloud.normals);
  }
}

TEST_CASE("a PLY of tristrips reads as their triangles, every one with the strip's winding", "[io][cloud]") {
  const auto dir = scratchDir("tristrips");
  // A strip 0 1 2 3 (two triangles), then -1 and a strip 2 3 4 (one).
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
      "element tristrips 1\nproperty list int int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 2 0\n"
      "8 0 1 2 3 -1 2 3 4\n";
  const Mesh mesh = readMesh(writeScratchFile(dir, "strips.ply", ply));
  REQUIRE(mesh.triangles.size() == 3);
  CHECK(mesh.triangles[0] == glm::uvec3(0, 1, 2));
  CHECK(mesh.triangles[1] == glm::uvec3(2, 1, 3));
  CHECK(mesh.triangles[2] == glm::uvec3(2, 3, 4));
  // All face +z, as the strip's first triangle does.
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
    CHECK(glm::cross(b - a, c - a).z > 0.0f);
  }
  const std::string bad = ply.substr(0, ply.rfind("8 0")) + "3 0 1 9\n";
  CHECK_THAT(inputErrorOf([&] { readMesh(writeScratchFile(dir, "bad.ply", bad)); }), Catch::Contains("tristrips 0 uses vertex 9"));
}
