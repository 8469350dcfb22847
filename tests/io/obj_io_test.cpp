// OBJ: corner formats, negative indices, per-vertex attributes only when consistent, write-back
// that keeps every line but v and vn, and the errors users will meet.
#include "io/obj_io.h"

#include <catch2/catch.hpp>
#include <fstream>

#include "io/io_test_helpers.h"
#include "io/mesh_io.h"
#include "io/obj_document.h"
#include "support/test_meshes.h"

using namespace sdm;
using namespace sdm::test;

namespace {

std::filesystem::path writeObjFile(const Mesh& mesh, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  writeObj(mesh, out);
  return path;
}

// A square of two triangles and a quad on top of it, every vertex with one vt and one vn.
const char* const kSquare =
    "# exported by hand\n"
    "mtllib square.mtl\n"
    "o square\n"
    "v 0 0 0 1 0 0\n"
    "v 1 0 0 0 1 0\n"
    "v 1 1 0 0 0 1\n"
    "v 0 1 0 1 1 1\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "vn 0 0 1\n"
    "g top\n"
    "usemtl red\n"
    "s 1\n"
    "f 1/1/1 2/2/1 3/3/1\n"
    "f -4/-4/-1 -2/-2/-1 -1/-1/-1\n"
    "usemtl blue\n"
    "f 1/1/1 2/2/1 3/3/1 4/4/1\n";

}  // namespace

TEST_CASE("OBJ: v/vt/vn corners, negative indices, quads, vertex colours", "[io][obj]") {
  const auto dir = scratchDir("obj-square");
  const Mesh mesh = readObj(writeScratchFile(dir, "square.obj", kSquare));
  REQUIRE(mesh.vertexCount() == 4);
  REQUIRE(mesh.faceCount() == 4);
  CHECK(mesh.triangles[0] == glm::uvec3(0, 1, 2));
  CHECK(mesh.triangles[1] == glm::uvec3(0, 2, 3));  // negative indices count back from the last v
  CHECK(mesh.triangles[2] == glm::uvec3(0, 1, 2));
  CHECK(mesh.triangles[3] == glm::uvec3(0, 2, 3));
  REQUIRE(mesh.texcoords.size() == 1);
  CHECK(mesh.texcoords[0][1] == glm::vec2(1, 1));  // glTF convention: v flipped
  CHECK(mesh.texcoords[0][3] == glm::vec2(0, 0));
  REQUIRE(mesh.normals.size() == 4);
  CHECK(mesh.normals[2] == glm::vec3(0, 0, 1));
  REQUIRE(mesh.colors.size() == 1);
  CHECK(mesh.colors[0][1] == glm::vec4(0, 1, 0, 1));

  const auto* document = dynamic_cast<const ObjDocument*>(mesh.source.get());
  REQUIRE(document != nullptr);
  CHECK(document->polygons.size() == 3);
  CHECK(document->normalLines.size() == 1);
}

TEST_CASE("OBJ: a vertex whose corners carry different texture coordinates is split, as glTF exporters split it", "[io][obj]") {
  const auto dir = scratchDir("obj-seam");
  const std::string common =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\nvn 0 0 1\n";
  // Vertex 2 is 2/2 in the first face and 2/4 in the second: a seam through it.
  const std::string seamText = common + "f 1/1 2/2 3/3\nf 2/4 4/2 3/3\n";
  const Mesh seam = readObj(writeScratchFile(dir, "seam.obj", seamText));
  REQUIRE(seam.vertexCount() == 5);
  CHECK(seam.triangles[0] == glm::uvec3(0, 1, 2));
  CHECK(seam.triangles[1] == glm::uvec3(3, 4, 2));
  CHECK(seam.positions[1] == seam.positions[3]);  // the two copies of vertex 2
  REQUIRE(seam.texcoords.size() == 1);
  CHECK(seam.texcoords[0][1] == glm::vec2(1, 1));      // vt 1 0, v flipped
  CHECK(seam.texcoords[0][3] == glm::vec2(0.5, 0.5));  // vt 0.5 0.5
  CHECK(seam.normals.empty());                          // no corner names a vn
  CHECK(fileVertexCount(seam) == 4);
  CHECK(meshVertexOfFileVertex(seam, 1) == 1);
  CHECK(meshVertexOfFileVertex(seam, 3) == 4);
  // Written back, the file is the same text, v lines from the first copy of each vertex.
  CHECK(readFile(writeObjFile(seam, dir / "seam-out.obj")) == seamText);
  Mesh moved = seam;
  for (glm::vec3& p : moved.positions) p.z = 2.0f;
  const Mesh again = readObj(writeObjFile(moved, dir / "moved.obj"));
  CHECK(again.triangles == seam.triangles);
  CHECK(sameBits(again.texcoords[0], seam.texcoords[0]));
  CHECK(again.positions[3].z == 2.0f);

  // Where some corners have no vt, there is no per-vertex value to give them: no texcoords.
  const Mesh partial =
      readObj(writeScratchFile(dir, "partial.obj", common + "f 1/1/1 2/2/1 3/3/1\nf 2 4 3\n"));
  CHECK(partial.texcoords.empty());
  CHECK(partial.normals.empty());
  CHECK(partial.vertexCount() == 4);
  // Two vt lines with the same value are one texture coordinate: no seam.
  const Mesh repeated =
      readObj(writeScratchFile(dir, "repeated.obj", common + "vt 1 0\nf 1/1 2/2 3/3\nf 2/5 4/4 3/3\n"));
  REQUIRE(repeated.texcoords.size() == 1);
  CHECK(repeated.vertexCount() == 4);
  CHECK(repeated.texcoords[0][1] == glm::vec2(1, 1));
  const Mesh plain = readObj(writeScratchFile(dir, "plain.obj", common + "f 1 2 3\n"));
  CHECK(plain.texcoords.empty());
  CHECK(plain.colors.empty());
  CHECK(plain.faceCount() == 1);
}

TEST_CASE("OBJ: a model with seams keeps its texture coordinates through glTF", "[io][obj]") {
  // One mesh vertex per distinct (vertex, texture corner) pair.
  const auto dir = scratchDir("obj-cube-seams");
  const SeamedCube seamed = seamedCubeObj();
  const Mesh cube = readObj(writeScratchFile(dir, "cube.obj", seamed.text));
  REQUIRE(seamed.distinctCorners > 8);
  REQUIRE(cube.vertexCount() == seamed.distinctCorners);
  REQUIRE(cube.texcoords.size() == 1);
  writeMesh(cube, dir / "cube.glb");
  const Mesh glb = readMesh(dir / "cube.glb");
  CHECK(glb.triangles == cube.triangles);
  REQUIRE(glb.texcoords.size() == 1);
  CHECK(sameBits(glb.texcoords[0], cube.texcoords[0]));
  CHECK(sameBits(glb.positions, cube.positions));
}

TEST_CASE("OBJ: writing back replaces v and vn lines and keeps everything else", "[io][obj]") {
  const auto dir = scratchDir("obj-write-back");
  Mesh mesh = readObj(writeScratchFile(dir, "square.obj", kSquare));
  for (glm::vec3& p : mesh.positions) p.z = 0.5f;
  // All four vertices share the one vn: it gets the normalized average of their normals.
  mesh.normals = {{1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0}};
  const std::string text = readFile(writeObjFile(mesh, dir / "out.obj"));
  const std::string expected =
      std::string(kSquare).replace(std::string(kSquare).find("v 0 0 0 1 0 0\n"), 56,
                                   "v 0 0 0.5 1 0 0\nv 1 0 0.5 0 1 0\nv 1 1 0.5 0 0 1\nv 0 1 0.5 1 1 1\n");
  const std::size_t vn = expected.find("vn 0 0 1");
  CHECK(text == std::string(expected).replace(vn, 8, "vn 0.70710677 0.70710677 0"));

  const Mesh again = readObj(dir / "out.obj");
  CHECK(sameBits(again.positions, mesh.positions));
  CHECK(again.triangles == mesh.triangles);
  CHECK(sameBits(again.texcoords[0], mesh.texcoords[0]));
}

TEST_CASE("OBJ: each vn used by one vertex gets that vertex's normal", "[io][obj]") {
  const auto dir = scratchDir("obj-normals");
  Mesh mesh = readObj(writeScratchFile(dir, "tri.obj",
                                       "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 9 9 9\n"
                                       "f 1//1 2//2 3//3\n"));
  CHECK(mesh.normals.size() == 3);
  mesh.normals = {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
  CHECK(readFile(writeObjFile(mesh, dir / "out.obj")) ==
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1 0 0\nvn 0 1 0\nvn 0 0 -1\nvn 9 9 9\nf 1//1 2//2 3//3\n");

  // Without normals in the mesh, they are computed from the new positions.
  mesh.normals.clear();
  mesh.positions[2] = glm::vec3(0, 0, 1);
  CHECK_THAT(readFile(writeObjFile(mesh, dir / "computed.obj")),
             Catch::Contains("vn 0 -1 0\nvn 0 -1 0\nvn 0 -1 0\nvn 9 9 9\n"));
}

TEST_CASE("OBJ: a mesh made in memory is written with its generic attributes", "[io][obj]") {
  const auto dir = scratchDir("obj-generic");
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  mesh.normals = {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.texcoords = {{{0, 0}, {1, 0}, {0, 1}, {0.5f, 0.25f}}};
  mesh.colors = {{{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0.5f, 0.25f, 0.125f, 1}}};
  const Mesh again = readObj(writeObjFile(mesh, dir / "out.obj"));
  CHECK_THAT(readFile(dir / "out.obj"), Catch::Contains("\nf 1/1/1 3/3/3 2/2/2\n"));
  CHECK(sameBits(again.positions, mesh.positions));
  CHECK(again.triangles == mesh.triangles);
  CHECK(sameBits(again.normals, mesh.normals));
  CHECK(sameBits(again.texcoords[0], mesh.texcoords[0]));
  REQUIRE(again.colors.size() == 1);
  for (std::size_t v = 0; v < 4; ++v)
    for (int c = 0; c < 4; ++c) CHECK(again.colors[0][v][c] == Approx(mesh.colors[0][v][c]).margin(1e-6));
}

TEST_CASE("OBJ: bad input is refused with the file, the problem and the line", "[io][obj][errors]") {
  const auto dir = scratchDir("obj-errors");
  auto errorFor = [&](const std::string& name, const std::string& text) {
    const auto path = writeScratchFile(dir, name, text);
    const std::string message = inputErrorOf([&] { readObj(path); });
    CHECK(message.find(path.string() + ": ") == 0);
    CHECK(message.find('\n') == std::string::npos);
    return message;
  };
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  CHECK_THAT(errorFor("range.obj", triangle + "f 1 2 4\n"),
             Catch::EndsWith("face 0 uses vertex 4 but only 3 are defined before it (line 4)"));
  CHECK_THAT(errorFor("negative.obj", triangle + "f -1 -2 -4\n"),
             Catch::Contains("uses vertex -4 but only 3 are defined"));
  CHECK_THAT(errorFor("zero.obj", triangle + "f 0 1 2\n"),
             Catch::Contains("uses index 0 in corner '0'; OBJ indices start at 1 (line 4)"));
  CHECK_THAT(errorFor("vt.obj", triangle + "vt 0 0\nf 1/1 2/2 3/1\n"),
             Catch::Contains("face 0 uses texture coordinate 2 but only 1 are defined before it (line 5)"));
  CHECK_THAT(errorFor("vn.obj", triangle + "f 1//1 2//1 3//1\n"),
             Catch::Contains("uses normal 1 but only 0 are defined"));
  CHECK_THAT(errorFor("number.obj", "v 0 0 0\nv 1 0,5 0\n"),
             Catch::EndsWith("'0,5' is not a number (line 2)"));
  CHECK_THAT(errorFor("index.obj", triangle + "f 1 2 x\n"),
             Catch::Contains("'x' is not an index in face 0's corner 'x' (line 4)"));
  CHECK_THAT(errorFor("digon.obj", triangle + "f 1 2\n"),
             Catch::EndsWith("face 0 has 2 vertices; a face needs at least 3 (line 4)"));
  CHECK_THAT(errorFor("short-v.obj", "v 0 0\n"),
             Catch::Contains("a v line needs x y z, this one has 2 numbers (line 1)"));
}

TEST_CASE("OBJ: a file without faces reads as vertices only", "[io][obj]") {
  const auto dir = scratchDir("obj-points");
  const Mesh points = readObj(writeScratchFile(dir, "points.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"));
  CHECK(points.vertexCount() == 2);
  CHECK(points.triangles.empty());
}
