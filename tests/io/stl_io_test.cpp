// STL: ASCII and binary (also binary files whose header starts with "solid"), welding, bad files.
#include "io/stl_io.h"

#include <catch2/catch.hpp>

#include "io/byte_order.h"
#include "io/io_test_helpers.h"
#include "mesh/mesh_report.h"

using namespace sdm;
using namespace sdm::test;

namespace {

std::filesystem::path cgalFile(const std::string& name) {
  return cgalMesh("bunny00").parent_path() / name;
}

const char* const kAsciiSquare =
    "solid square\n"
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 0 0 0\n      vertex 1 0 0\n      vertex 1 1 0\n"
    "    endloop\n"
    "  endfacet\n"
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 0 0 0\n      vertex 1 1 0\n      vertex 0 1 0\n"
    "    endloop\n"
    "  endfacet\n"
    "endsolid square\n";

// A binary STL of `triangles`, its header starting with "solid" as many exporters write it.
std::string binaryStl(const std::vector<std::array<glm::vec3, 3>>& triangles, std::uint32_t declared) {
  std::string bytes = "solid exported by a tool that should know better";
  bytes.resize(80, ' ');
  storeValue(bytes, declared, false);
  for (const auto& triangle : triangles) {
    for (int axis = 0; axis < 3; ++axis) storeValue(bytes, 0.0f, false);
    for (const glm::vec3& corner : triangle)
      for (int axis = 0; axis < 3; ++axis) storeValue(bytes, corner[axis], false);
    storeValue(bytes, std::uint16_t{0}, false);
  }
  return bytes;
}

const std::vector<std::array<glm::vec3, 3>> kTetrahedron = {
    {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}},
    {{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}},
    {{{0, 0, 0}, {0, 0, 1}, {0, 1, 0}}},
    {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
};

}  // namespace

TEST_CASE("STL: ASCII corners are welded into an indexed mesh", "[io][stl]") {
  const auto dir = scratchDir("stl-ascii");
  const Mesh mesh = readStl(writeScratchFile(dir, "square.stl", kAsciiSquare));
  REQUIRE(mesh.vertexCount() == 4);
  REQUIRE(mesh.faceCount() == 2);
  CHECK(mesh.positions[2] == glm::vec3(1, 1, 0));
  CHECK(mesh.triangles[0] == glm::uvec3(0, 1, 2));
  CHECK(mesh.triangles[1] == glm::uvec3(0, 2, 3));
}

TEST_CASE("STL: binary with a header starting with 'solid' is read as binary", "[io][stl]") {
  const auto dir = scratchDir("stl-binary");
  const Mesh mesh = readStl(writeScratchFile(dir, "tetra.stl", binaryStl(kTetrahedron, 4)));
  REQUIRE(mesh.vertexCount() == 4);
  REQUIRE(mesh.faceCount() == 4);
  CHECK(mesh.triangles[3] == glm::uvec3(2, 1, 3));  // vertices numbered by first appearance
  const MeshReport report = inspectMesh(mesh);
  CHECK(report.fittable());
}

TEST_CASE("STL: CGAL's pig.stl and sphere.stl", "[io][stl]") {
  for (const char* name : {"pig.stl", "sphere.stl"}) {
    INFO(name);
    const Mesh mesh = readStl(cgalFile(name));
    CHECK(mesh.faceCount() > 100);
    CHECK(mesh.vertexCount() < mesh.faceCount());  // welded: a closed mesh has about F/2 vertices
    const MeshReport report = inspectMesh(mesh);
    CHECK(report.duplicateVertices == 0);
    CHECK(report.unreferencedVertices == 0);
  }
}

TEST_CASE("STL: bad input is refused with the file and the place", "[io][stl][errors]") {
  const auto dir = scratchDir("stl-errors");
  auto errorFor = [&](const std::string& name, const std::string& bytes) {
    const auto path = writeScratchFile(dir, name, bytes);
    const std::string message = inputErrorOf([&] { readStl(path); });
    CHECK(message.find(path.string() + ": ") == 0);
    CHECK(message.find('\n') == std::string::npos);
    return message;
  };
  std::string truncated = binaryStl(kTetrahedron, 1000);
  truncated.resize(84 + 3 * 50 + 20);
  CHECK_THAT(errorFor("truncated.stl", truncated),
             Catch::EndsWith("binary STL declares 1000 triangles but holds 3"));
  CHECK_THAT(errorFor("tiny.stl", "abc"), Catch::Contains("too short for a binary STL"));

  const std::string square = kAsciiSquare;
  CHECK_THAT(
      errorFor("number.stl", std::string(square).replace(square.find("vertex 1 0 0"), 12, "vertex 1 O 0")),
      Catch::EndsWith("'O' is not a number (facet 0, line 5)"));
  CHECK_THAT(errorFor("keyword.stl", std::string(square).replace(square.find("endloop"), 7, "endlop")),
             Catch::EndsWith("expected 'vertex' or 'endloop', found 'endlop' (facet 0, line 7)"));
  CHECK_THAT(errorFor("cut.stl", square.substr(0, square.find("endfacet"))),
             Catch::EndsWith("file ends inside a facet, before 'endfacet' (facet 0, line 8)"));
  CHECK_THAT(errorFor("no-end.stl", square.substr(0, square.find("endsolid"))),
             Catch::EndsWith("file ends before 'endsolid' (line 15)"));
  CHECK_THAT(
      errorFor("digon.stl",
               "solid a\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n"
               "    endloop\n  endfacet\nendsolid a\n"),
      Catch::EndsWith("a facet has 2 vertices; it needs at least 3 (facet 0, line 6)"));
}
