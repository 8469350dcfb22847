// Which attributes each format leaves out, and the one line sdm prints for them.
#include <catch2/catch.hpp>

#include "io/attribute_loss.h"
#include "io/io_test_helpers.h"
#include "io/mesh_io.h"
#include "primitives/primitives.h"
#include "support/test_support.h"

using namespace sdm;

namespace {

Mesh withEverything() {
  Mesh mesh = makePrimitive(parsePrimitiveSpec("sphere:L1"));
  const std::size_t n = mesh.vertexCount();
  mesh.texcoords.assign(2, std::vector<glm::vec2>(n, glm::vec2(0.5f)));
  mesh.colors.assign(2, std::vector<glm::vec4>(n, glm::vec4(1.0f)));
  mesh.scalars.push_back({"_ERROR", std::vector<float>(n, 0.0f)});
  return mesh;
}

}  // namespace

TEST_CASE("each format says which attributes it leaves out", "[io]") {
  const Mesh mesh = withEverything();
  CHECK(attributesLeftOut(mesh, MeshFormat::Glb).empty());
  CHECK(attributesLeftOut(mesh, MeshFormat::Gltf).empty());
  CHECK(attributesLeftOut(mesh, MeshFormat::Obj) == std::vector<std::string>{"TEXCOORD_1", "COLOR_1", "_ERROR"});
  CHECK(attributesLeftOut(mesh, MeshFormat::Off) == std::vector<std::string>{"TEXCOORD_1", "COLOR_1", "_ERROR"});
  CHECK(attributesLeftOut(mesh, MeshFormat::Ply) == std::vector<std::string>{"TEXCOORD_1", "COLOR_1"});
  CHECK(attributesLeftOutLine(mesh, "out.obj", MeshFormat::Obj) ==
        "out.obj cannot carry TEXCOORD_1, COLOR_1, _ERROR: left out (.glb keeps them)");
  CHECK(attributesLeftOutLine(makePrimitive(parsePrimitiveSpec("sphere:L1")), "out.obj", MeshFormat::Obj).empty());
}

TEST_CASE("morph targets are left out of every format but glTF, and said so", "[io]") {
  Mesh mesh = makePrimitive(parsePrimitiveSpec("sphere:L1"));
  mesh.morphTargets.push_back({"mode_1", std::vector<glm::vec3>(mesh.vertexCount(), glm::vec3(0.1f))});
  mesh.morphTargets.push_back({"mode_2", std::vector<glm::vec3>(mesh.vertexCount(), glm::vec3(0.2f))});
  CHECK(attributesLeftOut(mesh, MeshFormat::Glb).empty());
  for (const MeshFormat format : {MeshFormat::Obj, MeshFormat::Ply, MeshFormat::Off})
    CHECK(attributesLeftOut(mesh, format) == std::vector<std::string>{"morph targets (2)"});
  CHECK(attributesLeftOutLine(mesh, "mean.obj", MeshFormat::Obj) ==
        "mean.obj cannot carry morph targets (2): left out (.glb keeps them)");
}

TEST_CASE("what a format leaves out is really not in the file it writes", "[io]") {
  // The claim checked against the writers: a PLY keeps the scalar and the first sets, not the second.
  const auto dir = test::scratchDir("attribute-loss");
  const Mesh mesh = withEverything();
  writeMesh(mesh, dir / "out.ply");
  const Mesh ply = readMesh(dir / "out.ply");
  CHECK(ply.texcoords.size() == 1);
  CHECK(ply.colors.size() == 1);
  CHECK_THAT(test::readFile(dir / "out.ply"), Catch::Contains("property float _error\n"));
  writeMesh(mesh, dir / "out.obj");
  const Mesh obj = readMesh(dir / "out.obj");
  CHECK(obj.texcoords.size() == 1);
  CHECK(obj.scalars.empty());
}

TEST_CASE("sdm convert names the attributes its output leaves out, in one line", "[io][cli]") {
  const auto dir = test::scratchDir("attribute-loss-cli");
  writeMesh(withEverything(), dir / "in.glb");
  const test::CommandResult toObj = test::runSdm("convert " + test::shellQuote((dir / "in.glb").string()) + " " +
                                                 test::shellQuote((dir / "out.obj").string()));
  REQUIRE(toObj.exitCode == 0);
  CHECK_THAT(toObj.err, Catch::Contains("out.obj cannot carry TEXCOORD_1, COLOR_1, _ERROR: left out (.glb keeps them)\n"));
  const test::CommandResult toGlb = test::runSdm("convert " + test::shellQuote((dir / "in.glb").string()) + " " +
                                                 test::shellQuote((dir / "out.glb").string()));
  REQUIRE(toGlb.exitCode == 0);
  CHECK_THAT(toGlb.err, !Catch::Contains("cannot carry"));
}
