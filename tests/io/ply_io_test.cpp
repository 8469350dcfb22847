// PLY: the three encodings, arbitrary properties and elements, write-back, and bad files.
#include "io/ply_io.h"

#include <catch2/catch.hpp>
#include <fstream>

#include "io/byte_order.h"
#include "io/io_test_helpers.h"
#include "io/ply_document.h"

using namespace sdm;
using namespace sdm::test;

namespace {

std::filesystem::path writePlyFile(const Mesh& mesh, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  writePly(mesh, out);
  return path;
}

std::filesystem::path cgalFile(const std::string& name) {
  return cgalMesh("bunny00").parent_path() / name;
}

// A quad with every kind of vertex attribute, an extra vertex property, an extra face property and
// an extra element.
const char* const kHeaderBody =
    "element vertex 4\n"
    "property float x\nproperty float y\nproperty float z\n"
    "property float nx\nproperty float ny\nproperty float nz\n"
    "property float s\nproperty float t\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
    "property int quality\n"
    "element face 1\n"
    "property list uchar int vertex_indices\n"
    "property uchar flags\n"
    "element edge 2\n"
    "property int vertex1\nproperty int vertex2\n"
    "end_header\n";

const char* const kAsciiQuad =
    "0 0 0 0 0 1 0 0 255 0 0 255 7\n"
    "1 0 0 0 0 1 1 0 0 255 0 255 8\n"
    "1 1 0 0 0 1 1 1 0 0 255 128 9\n"
    "0 1 0 0 0 1 0 1 255 255 255 255 -10\n"
    "4 0 1 2 3 5\n"
    "0 1\n"
    "2 3\n";

std::string asciiQuad() {
  return std::string("ply\nformat ascii 1.0\ncomment made by hand\n") + kHeaderBody + kAsciiQuad;
}

// The same quad, binary.
std::string binaryQuad(bool bigEndian) {
  std::string bytes = std::string("ply\nformat ") +
                      (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                      " 1.0\ncomment made by hand\n" + kHeaderBody;
  const float corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::uint8_t colors[4][4] = {
      {255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 128}, {255, 255, 255, 255}};
  const std::int32_t quality[4] = {7, 8, 9, -10};
  for (int v = 0; v < 4; ++v) {
    for (float value : {corners[v][0], corners[v][1], 0.0f, 0.0f, 0.0f, 1.0f, corners[v][0], corners[v][1]})
      storeValue(bytes, value, bigEndian);
    for (std::uint8_t channel : colors[v]) storeValue(bytes, channel, bigEndian);
    storeValue(bytes, quality[v], bigEndian);
  }
  storeValue(bytes, std::uint8_t{4}, bigEndian);
  for (std::int32_t index : {0, 1, 2, 3}) storeValue(bytes, index, bigEndian);
  storeValue(bytes, std::uint8_t{5}, bigEndian);
  for (std::int32_t index : {0, 1, 2, 3}) storeValue(bytes, index, bigEndian);
  return bytes;
}

void checkQuad(const Mesh& mesh) {
  REQUIRE(mesh.vertexCount() == 4);
  REQUIRE(mesh.faceCount() == 2);
  CHECK(mesh.positions[2] == glm::vec3(1, 1, 0));
  CHECK(mesh.triangles[0] == glm::uvec3(0, 1, 2));
  CHECK(mesh.triangles[1] == glm::uvec3(0, 2, 3));
  REQUIRE(mesh.normals.size() == 4);
  CHECK(mesh.normals[3] == glm::vec3(0, 0, 1));
  REQUIRE(mesh.texcoords.size() == 1);
  CHECK(mesh.texcoords[0][1] == glm::vec2(1, 1));  // glTF convention: v flipped
  CHECK(mesh.texcoords[0][2] == glm::vec2(1, 0));
  REQUIRE(mesh.colors.size() == 1);
  CHECK(mesh.colors[0][0] == glm::vec4(1, 0, 0, 1));
  CHECK(mesh.colors[0][2].w == Approx(128.0f / 255.0f));

  const auto* document = dynamic_cast<const PlyDocument*>(mesh.source.get());
  REQUIRE(document != nullptr);
  REQUIRE(document->elements.size() == 3);
  const PlyElement& edges = document->elements[2];
  CHECK(edges.name == "edge");
  CHECK(edges.find("vertex2")->values == std::vector<double>{1, 3});
  CHECK(document->find("vertex")->find("quality")->values == std::vector<double>{7, 8, 9, -10});
  CHECK(document->find("face")->find("flags")->values == std::vector<double>{5});
}

}  // namespace

TEST_CASE("PLY: an ASCII quad with every attribute, extra properties and an extra element", "[io][ply]") {
  const auto dir = scratchDir("ply-ascii");
  checkQuad(readPly(writeScratchFile(dir, "quad.ply", asciiQuad())));
}

TEST_CASE("PLY: binary little- and big-endian read the same as ASCII", "[io][ply]") {
  const auto dir = scratchDir("ply-binary");
  checkQuad(readPly(writeScratchFile(dir, "le.ply", binaryQuad(false))));
  checkQuad(readPly(writeScratchFile(dir, "be.ply", binaryQuad(true))));
}

TEST_CASE("PLY: writing back an unchanged binary mesh gives the same bytes", "[io][ply]") {
  const auto dir = scratchDir("ply-identity");
  for (bool bigEndian : {false, true}) {
    const std::string original = binaryQuad(bigEndian);
    const Mesh mesh = readPly(writeScratchFile(dir, "in.ply", original));
    CHECK(readFile(writePlyFile(mesh, dir / "out.ply")) == original);
  }
  const Mesh ascii = readPly(writeScratchFile(dir, "ascii.ply", asciiQuad()));
  CHECK(readFile(writePlyFile(ascii, dir / "ascii-out.ply")) == asciiQuad());
}

TEST_CASE("PLY: write-back replaces positions and normals, keeps the rest, appends scalars", "[io][ply]") {
  const auto dir = scratchDir("ply-write-back");
  Mesh mesh = readPly(writeScratchFile(dir, "quad.ply", asciiQuad()));
  for (glm::vec3& p : mesh.positions) p += glm::vec3(0.25f, -0.5f, 0.1f);
  mesh.normals[0] = glm::vec3(1, 0, 0);
  mesh.scalars.push_back({"_ERROR", {0.5f, 1.5f, 2.5f, 3.5f}});
  const std::string text = readFile(writePlyFile(mesh, dir / "out.ply"));
  CHECK(text.find("comment made by hand\n") != std::string::npos);
  CHECK(text.find("property int quality\nproperty float _error\nelement face 1\n") != std::string::npos);
  CHECK(text.find("\n0.25 -0.5 0.1 1 0 0 0 0 255 0 0 255 7 0.5\n") != std::string::npos);
  CHECK(text.find("\n4 0 1 2 3 5\n0 1\n2 3\n") != std::string::npos);

  const Mesh again = readPly(dir / "out.ply");
  CHECK(sameBits(again.positions, mesh.positions));
  CHECK(sameBits(again.normals, mesh.normals));
  CHECK(again.triangles == mesh.triangles);
  const auto* document = dynamic_cast<const PlyDocument*>(again.source.get());
  REQUIRE(document != nullptr);
  CHECK(document->find("vertex")->find("_error")->values == std::vector<double>{0.5, 1.5, 2.5, 3.5});
  CHECK(document->find("vertex")->find("quality")->values == std::vector<double>{7, 8, 9, -10});

  // Written again with a new error: the property is replaced, not repeated.
  Mesh third = again;
  third.scalars.push_back({"_ERROR", {9, 9, 9, 9}});
  const std::string thirdText = readFile(writePlyFile(third, dir / "third.ply"));
  CHECK(thirdText.find("_error") == thirdText.rfind("_error"));
  CHECK(thirdText.find(" -10 9\n") != std::string::npos);
}

TEST_CASE("PLY: a mesh made in memory is written as binary little-endian", "[io][ply]") {
  const auto dir = scratchDir("ply-generic");
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  mesh.normals = {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.texcoords = {{{0, 0}, {1, 0}, {0, 1}, {0.5f, 0.25f}}};
  mesh.colors = {{{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 0}}};
  mesh.scalars = {{"_ERROR", {0, 1, 2, 3}}};
  const Mesh again = readPly(writePlyFile(mesh, dir / "out.ply"));
  CHECK(readFile(dir / "out.ply").rfind("ply\nformat binary_little_endian 1.0\n", 0) == 0);
  CHECK(sameBits(again.positions, mesh.positions));
  CHECK(again.triangles == mesh.triangles);
  CHECK(sameBits(again.normals, mesh.normals));
  REQUIRE(again.texcoords.size() == 1);
  CHECK(sameBits(again.texcoords[0], mesh.texcoords[0]));
  REQUIRE(again.colors.size() == 1);
  CHECK(again.colors[0] == mesh.colors[0]);
  const auto* document = dynamic_cast<const PlyDocument*>(again.source.get());
  REQUIRE(document != nullptr);
  CHECK(document->find("vertex")->find("_error")->values == std::vector<double>{0, 1, 2, 3});
}

TEST_CASE("PLY: vertices without faces are a point cloud", "[io][ply]") {
  const auto dir = scratchDir("ply-points");
  const Mesh points = readPly(writeScratchFile(dir, "points.ply",
                                               "ply\nformat ascii 1.0\nelement vertex 2\n"
                                               "property double x\nproperty double y\nproperty double z\n"
                                               "property float nx\nproperty float ny\nproperty float nz\n"
                                               "end_header\n0.5 0 0 1 0 0\n-0.5 0 0 -1 0 0\n"));
  CHECK(points.vertexCount() == 2);
  CHECK(points.triangles.empty());
  CHECK(points.normals[1] == glm::vec3(-1, 0, 0));
  CHECK(readPly(writePlyFile(points, dir / "out.ply")).normals == points.normals);
}

TEST_CASE("PLY: CGAL's sphere.ply, b9.ply and colored_tetra.ply", "[io][ply]") {
  const auto dir = scratchDir("ply-cgal");
  const Mesh sphere = readPly(cgalFile("sphere.ply"));
  CHECK(sphere.vertexCount() == 162);
  CHECK(sphere.faceCount() == 320);
  CHECK(sphere.positions[1] == glm::vec3(0.4472f, 0.2236f, 0.0f));

  const Mesh b9 = readPly(cgalFile("b9.ply"));
  CHECK(b9.vertexCount() == 22300);
  CHECK(b9.triangles.empty());

  const Mesh tetra = readPly(cgalFile("colored_tetra.ply"));
  CHECK(tetra.vertexCount() == 4);
  CHECK(tetra.faceCount() == 4);
  CHECK(tetra.normals[0] == glm::vec3(-0.5f));
  REQUIRE(tetra.colors.size() == 1);
  CHECK(tetra.colors[0][0] == glm::vec4(1, 1, 0, 1));
  CHECK(tetra.colors[0][2].x == Approx(0.2158605f).epsilon(1e-4));  // sRGB 128 decoded to linear
  const std::string text = readFile(writePlyFile(tetra, dir / "tetra.ply"));
  CHECK(
      text.find("element edge 6\nproperty int vertex1\nproperty int vertex2\nproperty float confidence\n") !=
      std::string::npos);
  CHECK(text.find("\n3 0 1 2 255 0 0 -1\n") != std::string::npos);
  CHECK(text.find("\n2 3 0.6\n") != std::string::npos);
}

TEST_CASE("PLY: bad input is refused with the file and the place", "[io][ply][errors]") {
  const auto dir = scratchDir("ply-errors");
  auto errorFor = [&](const std::string& name, const std::string& bytes) {
    const auto path = writeScratchFile(dir, name, bytes);
    const std::string message = inputErrorOf([&] { readPly(path); });
    CHECK(message.find(path.string() + ": ") == 0);
    CHECK(message.find('\n') == std::string::npos);
    return message;
  };
  const std::string binary = binaryQuad(false);
  const std::size_t header = binary.find("end_header\n") + 11;
  CHECK_THAT(errorFor("cut-vertex.ply", binary.substr(0, header + 40 + 20)),
             Catch::EndsWith("file ends in vertex 1 of 4"));
  CHECK_THAT(errorFor("cut-face.ply", binary.substr(0, binary.size() - 16 - 5)),
             Catch::EndsWith("file ends in face 0 of 1"));
  CHECK_THAT(errorFor("cut-ascii.ply", asciiQuad().substr(0, asciiQuad().find("4 0 1 2 3"))),
             Catch::Contains("file ends in face 0 of 1 (line 28)"));

  std::string outOfRange = asciiQuad();
  outOfRange.replace(outOfRange.find("4 0 1 2 3 5"), 11, "4 0 1 9 3 5");
  CHECK_THAT(errorFor("range.ply", outOfRange),
             Catch::Contains("face 0 uses vertex 9 but the file has 4 vertices (face 0, line 29)"));
  std::string binaryRange = binary;
  binaryRange[header + 4 * 40 + 1 + 8] = 99;
  CHECK_THAT(errorFor("range-binary.ply", binaryRange),
             Catch::Contains("face 0 uses vertex 99 but the file has 4 vertices"));

  std::string malformed = asciiQuad();
  malformed.replace(malformed.find("1 1 0 0 0 1"), 1, "one");
  CHECK_THAT(errorFor("number.ply", malformed), Catch::Contains("'one' is not a number (vertex 2, line 27)"));
  std::string byteRange = asciiQuad();
  byteRange.replace(byteRange.find("255 0 0 255 7"), 3, "256");
  CHECK_THAT(errorFor("byte.ply", byteRange),
             Catch::Contains("'256' is out of range for its type (vertex 0, line 25)"));

  CHECK_THAT(errorFor("not.ply", "OFF\n"), Catch::Contains("not a PLY file"));
  CHECK_THAT(
      errorFor("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float16 x\nend_header\n"),
      Catch::EndsWith("unknown property type 'float16' (line 4)"));
  CHECK_THAT(errorFor("keyword.ply", "ply\nformat ascii 1.0\nelemnt vertex 1\n"),
             Catch::EndsWith("unknown header line starting with 'elemnt' (line 3)"));
  CHECK_THAT(errorFor("format.ply", "ply\nformat binary 1.0\n"),
             Catch::Contains("unknown PLY format 'binary' (expected"));
  CHECK_THAT(errorFor("no-end.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"),
             Catch::Contains("no end_header"));
  CHECK_THAT(
      errorFor("no-x.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float y\nend_header\n1\n"),
      Catch::Contains("lacks one of the properties x, y, z"));
  CHECK_THAT(errorFor("no-vertex.ply", "ply\nformat ascii 1.0\nend_header\n"),
             Catch::Contains("no vertex element"));
  CHECK_THAT(
      errorFor(
          "digon.ply",
          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
          "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"),
      Catch::Contains("face 0 has 2 vertices; a face needs at least 3 (face 0, line 13)"));
}

TEST_CASE("PLY: headers declaring 2^31 vertices in a few bytes are refused at once", "[io][ply][errors]") {
  const auto dir = scratchDir("ply-absurd");
  for (const char* format : {"ascii", "binary_little_endian"}) {
    std::string bytes =
        std::string("ply\nformat ") + format +
        " 1.0\nelement vertex 2147483648\nproperty float x\nproperty float y\nproperty float z\n"
        "end_header\n";
    for (int v = 0; v < 8; ++v) bytes += "0 0 0\n";  // 48 bytes of body: a header may lie, bytes cannot
    const auto path = writeScratchFile(dir, std::string(format) + ".ply", bytes);
    // Refused from the file's size, before any reservation for 2^31 vertices.
    CHECK_THAT(inputErrorOf([&] { readPly(path); }), Catch::Contains("of 2147483648"));
  }
  const auto list =
      writeScratchFile(dir, "list.ply",
                       "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
                       "property float y\nproperty float z\nelement face 1\n"
                       "property list uint int vertex_indices\nend_header\n\xff\xff\xff\x7f");
  CHECK_THAT(inputErrorOf([&] { readPly(list); }), Catch::EndsWith("file ends in face 0 of 1"));
}

TEST_CASE("PLY: memory follows what the body holds, not what a list might hold", "[io][ply]") {
  // 100,000 empty lists in 100,000 bytes: a valid file. Each instance gets one list offset; no
  // room is set aside for items that never come (3 per list would be 2.4 MB of doubles).
  constexpr std::size_t n = 100000;
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
      "element group " +
      std::to_string(n) + "\nproperty list uchar int members\nend_header\n";
  const float corners[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bytes.append(reinterpret_cast<const char*>(corners), sizeof corners);
  const std::uint8_t face[13] = {3, 0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0};
  bytes.append(reinterpret_cast<const char*>(face), sizeof face);
  bytes.append(n, '\0');
  const auto dir = scratchDir("ply-memory");
  const Mesh mesh = readPly(writeScratchFile(dir, "groups.ply", bytes));
  CHECK(mesh.faceCount() == 1);
  const auto& document = dynamic_cast<const PlyDocument&>(*mesh.source);
  const PlyProperty& members = document.find("group")->properties[0];
  CHECK(members.listOffsets.size() == n + 1);
  CHECK(members.listOffsets.capacity() == n + 1);
  CHECK(members.values.empty());
  CHECK(members.values.capacity() == 0);
}
