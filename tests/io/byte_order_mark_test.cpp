// A UTF-8 byte-order mark at the start of a text file is not data: the first line reads as if it
// were not there, in every text format.
#include <catch2/catch.hpp>

#include "io/io_test_helpers.h"
#include "io/mesh_io.h"
#include "io/obj_io.h"

using namespace sdm;
using namespace sdm::test;

namespace {

const std::string kBom = "\xEF\xBB\xBF";

void requireTriangle(const Mesh& mesh) {
  REQUIRE(mesh.vertexCount() == 3);
  REQUIRE(mesh.faceCount() == 1);
  CHECK(mesh.positions[0] == glm::vec3(0.5f, 0, 0));
  CHECK(mesh.positions[1] == glm::vec3(1, 0, 0));
  CHECK(mesh.positions[2] == glm::vec3(0, 1, 0));
  CHECK(mesh.triangles[0] == glm::uvec3(0, 1, 2));
}

}  // namespace

TEST_CASE("BOM: an OBJ keeps its first vertex and its indices", "[io][bom]") {
  const auto dir = scratchDir("bom-obj");
  const auto path = writeScratchFile(dir, "bom.obj", kBom + "v 0.5 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const Mesh mesh = readMesh(path);
  requireTriangle(mesh);

  // Written back from its document, the file has the same lines (without the mark).
  std::ostringstream out;
  writeObj(mesh, out);
  CHECK(out.str() == "v 0.5 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
}

TEST_CASE("BOM: OFF, PLY, ASCII STL and glTF read as without it", "[io][bom]") {
  const auto dir = scratchDir("bom-others");
  requireTriangle(
      readMesh(writeScratchFile(dir, "bom.off", kBom + "OFF\n3 1 0\n0.5 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")));
  requireTriangle(readMesh(writeScratchFile(
      dir, "bom.ply",
      kBom + "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0.5 0 0\n1 0 0\n0 1 0\n3 0 "
             "1 2\n")));

  const Mesh stl =
      readMesh(writeScratchFile(dir, "bom.stl",
                                kBom + "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0.5 0 0\n"
                                       "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n"));
  requireTriangle(stl);

  // A glTF whose one triangle (no indices) has its positions in a data URI.
  const std::string gltf =
      kBom +
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)"
      R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
      R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAPwAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
  requireTriangle(readMesh(writeScratchFile(dir, "bom.gltf", gltf)));
}
