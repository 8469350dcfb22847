// An OBJ template with texture seams through `sdm fit`: the .glb and .obj it writes keep the
// template's faces and texture coordinates, and feature indices name the file's own vertices.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "io/mesh_io.h"
#include "io/obj_document.h"
#include "pipeline/fit_job.h"
#include "support/test_meshes.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;

namespace {

std::string seamedCube() { return seamedCubeObj().text; }

}  // namespace

TEST_CASE("a fitted OBJ template with seams keeps its faces and texture coordinates in .glb and .obj", "[cli][fit]") {
  const auto dir = scratchDir("fit-seams");
  writeFile(dir / "cube.obj", seamedCube());
  const Mesh cube = readMesh(dir / "cube.obj");
  REQUIRE(cube.texcoords.size() == 1);
  REQUIRE(cube.vertexCount() > 8);
  for (const char* name : {"fit.glb", "fit.obj"}) {
    INFO(name);
    const CommandResult result = runSdm("fit " + shellQuote((dir / "cube.obj").string()) + " sphere:L3 --seed 1 -o " +
                                        shellQuote((dir / name).string()));
    INFO(result.err);
    REQUIRE(result.exitCode == 0);
    const Mesh fitted = readMesh(dir / name);
    CHECK(fitted.triangles == cube.triangles);
    REQUIRE(fitted.texcoords.size() == 1);
    CHECK(fitted.texcoords[0] == cube.texcoords[0]);
  }
  // The OBJ written back keeps every line but the v lines.
  const std::string written = readFile(dir / "fit.obj");
  const std::string original = seamedCube();
  CHECK(written.substr(written.find("vt ")) == original.substr(original.find("vt ")));
}

TEST_CASE("feature indices name an OBJ's own vertices, also where its seams split them", "[cli][fit]") {
  const auto dir = scratchDir("fit-seams-features");
  writeFile(dir / "cube.obj", seamedCube());
  // File vertex 1 is "v 1 0 0"; the split mesh's vertex 1 is another corner of the cube.
  writeFile(dir / "features.json", nlohmann::json{{"features", {{{"vertex", 1}, {"point", {0, 0, 1}}}}}}.dump());
  FitRequest request;
  request.templateInput = (dir / "cube.obj").string();
  request.targetInput = "sphere:L3";
  request.featuresFile = (dir / "features.json").string();
  const PreparedFit prepared = prepareFit(request);
  REQUIRE(prepared.problem.features.size() == 1);
  CHECK(prepared.problem.rest[prepared.problem.features[0].vertex] == glm::vec3(1, 0, 0));
  // Past the file's 8 vertices is out of range, though the split mesh has more.
  writeFile(dir / "features.json", nlohmann::json{{"features", {{{"vertex", 8}, {"point", {0, 0, 1}}}}}}.dump());
  CHECK_THROWS_WITH(prepareFit(request), Catch::Contains("but the template has 8 vertices"));
}

TEST_CASE("a fitted glTF template with seams and two more attributes keeps its faces and attributes", "[cli][fit]") {
  const auto dir = scratchDir("fit-gltf-seams");
  writeFile(dir / "cube.obj", seamedCube());
  Mesh cube = readMesh(dir / "cube.obj");
  cube.source.reset();
  // A second texture set and vertex colours, different at the seam's copies too.
  std::vector<glm::vec2> second;
  std::vector<glm::vec4> colours;
  for (std::size_t v = 0; v < cube.vertexCount(); ++v) {
    second.push_back({0.01f * float(v), 1.0f - 0.02f * float(v)});
    colours.push_back({0.5f, 0.03f * float(v), 0.25f, 1.0f});
  }
  cube.texcoords.push_back(second);
  cube.colors.push_back(colours);
  writeMesh(cube, dir / "template.glb");
  const Mesh templ = readMesh(dir / "template.glb");
  REQUIRE(templ.texcoords.size() == 2);
  REQUIRE(templ.colors.size() == 1);
  const CommandResult result = runSdm("fit " + shellQuote((dir / "template.glb").string()) +
                                      " sphere:L3 --seed 1 -o " + shellQuote((dir / "fit.glb").string()));
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  const Mesh fitted = readMesh(dir / "fit.glb");
  CHECK(fitted.triangles == templ.triangles);
  REQUIRE(fitted.texcoords.size() == 2);
  CHECK(fitted.texcoords[0] == templ.texcoords[0]);
  CHECK(fitted.texcoords[1] == templ.texcoords[1]);
  REQUIRE(fitted.colors.size() == 1);
  CHECK(fitted.colors[0] == templ.colors[0]);
  CHECK(fitted.positions != templ.positions);  // it was fitted
}
