// OFF: the header variants, polygons and their write-back, and the errors users will meet.
#include "io/off_io.h"

#include <catch2/catch.hpp>
#include <fstream>

#include "io/color_space.h"
#include "io/io_test_helpers.h"
#include "io/off_document.h"

using namespace sdm;
using namespace sdm::test;

namespace {

std::filesystem::path writeOffFile(const Mesh& mesh, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  writeOff(mesh, out);
  return path;
}

// A unit cube: 8 vertices, 6 quads, comments in odd places.
const char* const kCube =
    "# a cube\n"
    "OFF\n"
    "8 6 12  # vertices faces edges\n"
    "\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
    "0 0 1\n1 0 1\n1 1 1\n0 1 1   # last vertex\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

}  // namespace

TEST_CASE("OFF: a cube of quads reads as fan-triangulated faces, polygons kept", "[io][off]") {
  const auto dir = scratchDir("off-cube");
  const Mesh mesh = readOff(writeScratchFile(dir, "cube.off", kCube));
  REQUIRE(mesh.vertexCount() == 8);
  REQUIRE(mesh.faceCount() == 12);
  CHECK(mesh.positions[6] == glm::vec3(1, 1, 1));
  CHECK(mesh.triangles[0] == glm::uvec3(0, 3, 2));
  CHECK(mesh.triangles[1] == glm::uvec3(0, 2, 1));
  CHECK(mesh.triangles[11] == glm::uvec3(3, 4, 7));
  CHECK(mesh.normals.empty());
  CHECK(mesh.colors.empty());

  const auto* document = dynamic_cast<const OffDocument*>(mesh.source.get());
  REQUIRE(document != nullptr);
  CHECK(document->polygons.size() == 6);
  CHECK(document->edgeCount == 12);
}

TEST_CASE("OFF: writing back keeps polygons, face order and the edge count", "[io][off]") {
  const auto dir = scratchDir("off-cube-write");
  Mesh mesh = readOff(writeScratchFile(dir, "cube.off", kCube));
  for (glm::vec3& p : mesh.positions) p = p * 2.0f - 0.5f;  // as a fit would move them
  const std::string text = readFile(writeOffFile(mesh, dir / "out.off"));
  CHECK(text.rfind("OFF\n8 6 12\n", 0) == 0);
  CHECK(text.find("\n4 0 3 2 1\n4 4 5 6 7\n") != std::string::npos);
  CHECK(text.find("\n1.5 1.5 1.5\n") != std::string::npos);

  const Mesh again = readOff(dir / "out.off");
  CHECK(sameBits(again.positions, mesh.positions));
  CHECK(again.triangles == mesh.triangles);
}

TEST_CASE("OFF: COFF colours (bytes or fractions) and face colours", "[io][off]") {
  const auto dir = scratchDir("off-colors");
  const Mesh mesh = readOff(writeScratchFile(dir, "colored.off",
                                             "COFF\n4 2 0\n"
                                             "0 0 0 255 0 0 255\n"
                                             "1 0 0 0 255 0 255\n"
                                             "1 1 0 0 0 255 128\n"
                                             "0 1 0 255 255 255 255\n"
                                             "3 0 1 2 0.9 0 0\n"
                                             "3 0 2 3\n"));
  REQUIRE(mesh.colors.size() == 1);
  CHECK(mesh.colors[0][0].x == Approx(1.0f));
  CHECK(mesh.colors[0][0].y == Approx(0.0f));
  CHECK(mesh.colors[0][2].w == Approx(128.0f / 255.0f));
  CHECK(mesh.colors[0][3] == glm::vec4(1.0f));

  const std::string text = readFile(writeOffFile(mesh, dir / "out.off"));
  CHECK(text.rfind("COFF\n4 2 0\n", 0) == 0);
  CHECK(text.find("\n1 1 0 0 0 255 128\n") != std::string::npos);  // vertex colour as written
  CHECK(text.find("\n3 0 1 2 0.9 0 0\n") != std::string::npos);    // face colour as written
  CHECK(text.find("\n3 0 2 3\n") != std::string::npos);
}

TEST_CASE("OFF: CGAL's mesh_with_colors (comments before the header, float colours, a pentagon)",
          "[io][off]") {
  const Mesh mesh = readOff(std::filesystem::path(cgalMesh("mesh_with_colors")));
  CHECK(mesh.vertexCount() == 8);
  CHECK(mesh.faceCount() == 6);  // three triangles and a pentagon
  REQUIRE(mesh.colors.size() == 1);
  CHECK(mesh.colors[0][0].x == Approx(srgbToLinear(0.9f)).epsilon(1e-5));
  CHECK(mesh.colors[0][0].w == 1.0f);
}

TEST_CASE("OFF: NOFF normals, STOFF texture coordinates, 4OFF and nOFF", "[io][off]") {
  const auto dir = scratchDir("off-variants");
  const Mesh normals = readOff(
      writeScratchFile(dir, "n.off", "NOFF 3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0.6 0.8\n3 0 1 2\n"));
  REQUIRE(normals.normals.size() == 3);
  CHECK(normals.normals[2] == glm::vec3(0, 0.6f, 0.8f));

  const Mesh textured =
      readOff(writeScratchFile(dir, "st.off", "STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 0.25\n3 0 1 2\n"));
  REQUIRE(textured.texcoords.size() == 1);
  CHECK(textured.texcoords[0][2] == glm::vec2(0.0f, 0.75f));  // glTF convention: v flipped

  const Mesh homogeneous =
      readOff(writeScratchFile(dir, "4.off", "4OFF\n3 1 0\n2 0 0 2\n4 0 0 2\n0 6 0 2\n3 0 1 2\n"));
  CHECK(homogeneous.positions[1] == glm::vec3(2, 0, 0));
  CHECK(homogeneous.positions[2] == glm::vec3(0, 3, 0));

  const Mesh dimension =
      readOff(writeScratchFile(dir, "dim.off", "nOFF\n3\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  CHECK(dimension.faceCount() == 1);

  const Mesh headerless = readOff(writeScratchFile(dir, "bare.off", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  CHECK(headerless.vertexCount() == 3);

  const Mesh crlf =
      readOff(writeScratchFile(dir, "crlf.off", "OFF\r\n3 1\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n"));
  CHECK(crlf.triangles[0] == glm::uvec3(0, 1, 2));
}

TEST_CASE("OFF: a mesh made in memory is written with its generic attributes", "[io][off]") {
  const auto dir = scratchDir("off-generic");
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  mesh.normals = {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.colors = {{{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 0}}};
  const Mesh again = readOff(writeOffFile(mesh, dir / "out.off"));
  CHECK(readFile(dir / "out.off").rfind("CNOFF\n4 4 0\n", 0) == 0);
  CHECK(sameBits(again.positions, mesh.positions));
  CHECK(again.triangles == mesh.triangles);
  CHECK(sameBits(again.normals, mesh.normals));
  REQUIRE(again.colors.size() == 1);
  for (std::size_t v = 0; v < 4; ++v)
    for (int c = 0; c < 4; ++c) CHECK(again.colors[0][v][c] == Approx(mesh.colors[0][v][c]).margin(1e-6));
}

TEST_CASE("OFF: a changed face list falls back to writing triangles", "[io][off]") {
  const auto dir = scratchDir("off-changed");
  Mesh mesh = readOff(writeScratchFile(dir, "cube.off", kCube));
  std::swap(mesh.triangles[0], mesh.triangles[1]);
  const std::string text = readFile(writeOffFile(mesh, dir / "out.off"));
  CHECK(text.rfind("OFF\n8 12 0\n", 0) == 0);
  CHECK(readOff(dir / "out.off").triangles == mesh.triangles);
}

TEST_CASE("OFF: bad input is refused with the file, the problem and the line", "[io][off][errors]") {
  const auto dir = scratchDir("off-errors");
  auto errorFor = [&](const std::string& name, const std::string& text) {
    const auto path = writeScratchFile(dir, name, text);
    const std::string message = inputErrorOf([&] { readOff(path); });
    CHECK(message.find(path.string()) == 0);
    CHECK(message.find('\n') == std::string::npos);
    return message;
  };

  CHECK(errorFor("short.off", "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n") ==
        (dir / "short.off").string() + ": header declares 8 vertices but the file ends after 5 (line 7)");
  CHECK_THAT(errorFor("few-faces.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
             Catch::Contains("header declares 2 faces but the file ends after 1 (line 6)"));
  CHECK_THAT(errorFor("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
             Catch::Contains("face 0 uses vertex 7 but the file has 3 vertices (line 6)"));
  CHECK_THAT(errorFor("nan.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"),
             Catch::Contains("'zero' is not a number (vertex 1, line 4)"));
  CHECK_THAT(errorFor("digon.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"),
             Catch::Contains("face 0 has 2 vertices; a face needs at least 3 (line 6)"));
  CHECK_THAT(errorFor("cut-face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"),
             Catch::Contains("face 0 lists 3 of its 4 vertices (line 6)"));
  CHECK_THAT(errorFor("negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
             Catch::Contains("'-1' is not a vertex index (face 0, line 6)"));
  CHECK_THAT(errorFor("two-numbers.off", "OFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
             Catch::Contains("vertex 0 has 2 numbers"));
  CHECK_THAT(errorFor("counts.off", "OFF\nmany 1 0\n"),
             Catch::Contains("vertex count 'many' is not a whole number (line 2)"));
  CHECK_THAT(errorFor("not-off.off", "PLY\n3 1 0\n"), Catch::Contains("not an OFF file"));
  CHECK_THAT(errorFor("comments.off", "# nothing\n\n"), Catch::Contains("no OFF header"));
  CHECK_THAT(errorFor("binary.off", "OFF BINARY\n"), Catch::Contains("binary OFF is not supported"));
  CHECK_THAT(errorFor("huge.off", "OFF\n5000000000 1 0\n"), Catch::Contains("at most 4294967295"));
}

TEST_CASE("OFF: a header declaring 2^31 vertices in 100 bytes is refused at once", "[io][off][errors]") {
  const auto dir = scratchDir("off-absurd");
  std::string text = "OFF\n2147483648 2147483647 0\n";
  while (text.size() < 100) text += "0 0 0\n";
  const auto path = writeScratchFile(dir, "absurd.off", text.substr(0, 100));
  // Refused from the file's size, before any reservation for 2^31 vertices.
  CHECK_THAT(inputErrorOf([&] { readOff(path); }), Catch::Contains("header declares 2147483648 vertices but the file ends after"));
}
