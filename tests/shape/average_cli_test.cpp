// sdm average end to end: the mean and the modes read back from the written files, the report's
// coefficients rebuilding each aligned input, the template's attributes kept, and the manifest.
#include <catch2/catch.hpp>

#include <array>
#include <glm/geometric.hpp>

#include "io/mesh_io.h"
#include "shape/shape_test_helpers.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;

namespace {

using Json = nlohmann::json;

std::string quote(const std::filesystem::path& path) {
  return shellQuote(path.string());
}

// Writes each shape on the sphere's connectivity as DIR/fit<i>.glb; returns the paths as arguments.
std::string writeFits(const std::filesystem::path& dir, const Mesh& mesh,
                      const std::vector<std::vector<glm::vec3>>& shapes,
                      const std::string& extension = ".glb") {
  std::string arguments;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const auto path = dir / ("fit" + std::to_string(i) + extension);
    writeWithPositions(mesh, shapes[i], path);
    arguments += ' ';  // a char, not " " + ...: that trips GCC 12's -Wrestrict
    arguments += quote(path);
  }
  return arguments;
}

std::vector<glm::vec3> applyReportTransform(const Json& transform, const std::vector<glm::vec3>& points) {
  const Json& r = transform["rotation"];
  const double scale = transform["scale"];
  const glm::dvec3 t(transform["translation"][0], transform["translation"][1], transform["translation"][2]);
  std::vector<glm::vec3> out;
  for (const glm::vec3& p : points) {
    glm::dvec3 q;
    for (int row = 0; row < 3; ++row)
      q[row] = double(r[row][0]) * p.x + double(r[row][1]) * p.y + double(r[row][2]) * p.z;
    out.push_back(glm::vec3(scale * q + t));
  }
  return out;
}

// Shapes varying along two fields, each also rotated and moved.
std::vector<std::vector<glm::vec3>> posedShapes(const std::vector<glm::vec3>& base) {
  const std::vector<glm::vec3> d = bumpField(base);
  std::vector<glm::vec3> e;
  for (const glm::vec3& p : base) e.push_back({0.1f * p.z, 0.0f, -0.15f * p.y * p.z});
  const float t[] = {-1.0f, 0.5f, 2.0f, 0.0f};
  const float s[] = {0.5f, -1.0f, 0.2f, 0.8f};
  std::vector<std::vector<glm::vec3>> shapes;
  for (int i = 0; i < 4; ++i)
    shapes.push_back(moved(displaced(displaced(base, d, t[i]), e, s[i]),
                           rotation({1.0, 0.5 * i, -1.0}, 30.0 * i), {0.5 * i, -1.0 * i, 2.0}));
  return shapes;
}

// sphereL2 with every vertex above z = 0.5 split into four copies at one position, each used by
// some of its faces, as a glTF exporter splits vertices at UV seams. copyOf: copy -> sphere vertex.
struct SeamedSphere {
  Mesh mesh;
  std::vector<std::uint32_t> copyOf;
};
SeamedSphere seamedSphere(const Mesh& sphere) {
  SeamedSphere out{sphere, {}};
  out.mesh.normals.clear();
  const std::size_t n = sphere.vertexCount();
  for (std::uint32_t v = 0; v < n; ++v) out.copyOf.push_back(v);
  std::vector<std::array<std::uint32_t, 4>> copies(n);
  std::vector<std::uint32_t> uses(n, 0);
  for (std::uint32_t v = 0; v < n; ++v) {
    copies[v].fill(v);
    if (sphere.positions[v].z <= 0.5f) continue;
    for (int c = 1; c < 4; ++c) {
      copies[v][c] = std::uint32_t(out.mesh.positions.size());
      out.mesh.positions.push_back(sphere.positions[v]);
      out.copyOf.push_back(v);
    }
  }
  for (glm::uvec3& t : out.mesh.triangles)
    for (int k = 0; k < 3; ++k) t[k] = copies[t[k]][uses[t[k]]++ % 4];
  return out;
}

}  // namespace

TEST_CASE("sdm average of identical fits is that fit", "[shape][average][cli]") {
  const auto dir = scratchDir("average-identical");
  const Mesh sphere = sphereL2();
  const std::string fits = writeFits(dir, sphere, {sphere.positions, sphere.positions, sphere.positions});
  for (const char* align : {"none", "rigid"}) {
    const auto out = dir / (std::string("mean-") + align + ".glb");
    const CommandResult result = runSdm("average" + fits + " -o " + quote(out) + " --align " + align);
    INFO(result.err);
    REQUIRE(result.exitCode == 0);
    const Mesh mean = readMesh(out);
    REQUIRE(mean.triangles == sphere.triangles);
    if (std::string(align) == "none")
      CHECK(mean.positions == sphere.positions);
    else
      CHECK(maxDistance(mean.positions, sphere.positions) < 1e-6);
  }
}

TEST_CASE("sdm average: the known mean, the first mode along d, rebuilt inputs", "[shape][average][cli]") {
  const auto dir = scratchDir("average-known");
  const Mesh sphere = sphereL2();
  const std::vector<glm::vec3> d = bumpField(sphere.positions);
  const std::vector<float> t{-1.0f, 0.5f, 2.0f, 1.5f};
  std::vector<std::vector<glm::vec3>> shapes;
  for (float ti : t) shapes.push_back(displaced(sphere.positions, d, ti));
  const auto out = dir / "mean.glb";
  const auto report = dir / "mean.json";
  const CommandResult result = runSdm("average" + writeFits(dir, sphere, shapes) + " -o " + quote(out) +
                                      " --modes 3 --report " + quote(report));
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  CHECK(maxDistance(readMesh(out).positions, displaced(sphere.positions, d, 0.75f)) < 1e-5);

  const WrittenMorphTargets written = readMorphTargets(out);
  REQUIRE(written.displacements.size() == 3);
  // The first mode is d scaled to one standard deviation of t: |mode| = std(t) |d|.
  double dd = 0.0, md = 0.0, mm = 0.0;
  for (std::size_t v = 0; v < d.size(); ++v) {
    dd += glm::dot(d[v], d[v]), mm += glm::dot(written.displacements[0][v], written.displacements[0][v]);
    md += glm::dot(written.displacements[0][v], d[v]);
  }
  CHECK(std::abs(md) / std::sqrt(dd * mm) == Approx(1.0).epsilon(1e-6));
  double variance = 0.0;
  for (float ti : t) variance += (ti - 0.75) * (ti - 0.75) / 3.0;
  CHECK(std::sqrt(mm) == Approx(std::sqrt(variance * dd)).epsilon(1e-5));
  REQUIRE(written.extras["sdm_modes"].size() == 3);
  CHECK(double(written.extras["sdm_modes"][0]["variance_share"]) == Approx(1.0).epsilon(1e-6));
  CHECK(written.extras["targetNames"] == Json::array({"mode_1", "mode_2", "mode_3"}));
}

TEST_CASE("sdm average --align rigid: posed inputs rebuilt from the mean, the morph targets and the report",
          "[shape][average][cli]") {
  const auto dir = scratchDir("average-rebuild");
  const Mesh sphere = sphereL2();
  const std::vector<std::vector<glm::vec3>> shapes = posedShapes(sphere.positions);
  const std::string fits = writeFits(dir, sphere, shapes);
  for (const char* align : {"rigid", "similarity"}) {
    SECTION(align) {
      const auto out = dir / "mean.glb";
      const auto reportPath = dir / "mean.json";
      const CommandResult result = runSdm("average" + fits + " -o " + quote(out) + " --align " + align +
                                          " --modes 3 --report " + quote(reportPath));
      INFO(result.err);
      REQUIRE(result.exitCode == 0);
      const Json report = Json::parse(readFile(reportPath));
      const Mesh mean = readMesh(out);
      const WrittenMorphTargets written = readMorphTargets(out);
      REQUIRE(written.displacements.size() == 3);
      REQUIRE(report["inputs"].size() == shapes.size());
      CHECK(report["alignment"]["kind"] == align);
      double shares = 0.0;
      for (const Json& mode : report["modes"]) shares += double(mode["variance_share"]);
      CHECK(shares == Approx(1.0).epsilon(1e-6));
      REQUIRE(written.extras["sdm_modes"].size() == 3);
      for (std::size_t k = 0; k < 3; ++k)
        CHECK(double(written.extras["sdm_modes"][k]["std_dev"]) ==
              Approx(double(report["modes"][k]["std_dev"])));
      for (std::size_t i = 0; i < shapes.size(); ++i) {
        const Json& input = report["inputs"][i];
        std::vector<glm::vec3> rebuilt = mean.positions;
        for (std::size_t k = 0; k < 3; ++k)
          for (std::size_t v = 0; v < rebuilt.size(); ++v)
            rebuilt[v] += float(double(input["coefficients"][k])) * written.displacements[k][v];
        CHECK(maxDistance(rebuilt, applyReportTransform(input["transform"], shapes[i])) < 1e-4);
      }
      if (std::string(align) == "rigid")
        for (const Json& input : report["inputs"]) CHECK(double(input["transform"]["scale"]) == 1.0);
    }
  }
}

TEST_CASE("sdm average --align rigid: moved copies of one shape average back to it",
          "[shape][average][cli]") {
  const auto dir = scratchDir("average-rigid-copies");
  const Mesh sphere = sphereL2();
  const std::vector<glm::vec3> shape = displaced(sphere.positions, bumpField(sphere.positions), 1.0f);
  const std::vector<std::vector<glm::vec3>> copies{shape, moved(shape, rotation({0, 1, 0}, 90.0), {3, 0, 0}),
                                                   moved(shape, rotation({1, 1, 1}, -45.0), {0, -2, 1})};
  const auto out = dir / "mean.glb";
  const CommandResult result =
      runSdm("average" + writeFits(dir, sphere, copies) + " -o " + quote(out) + " --align rigid");
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  // The mean lies in the first input's frame.
  CHECK(maxDistance(readMesh(out).positions, shape) < 1e-5);
  // Without alignment the copies blur into something else.
  const auto blurred = dir / "blurred.glb";
  REQUIRE(runSdm("average" + writeFits(dir, sphere, copies) + " -o " + quote(blurred)).exitCode == 0);
  CHECK(maxDistance(readMesh(blurred).positions, shape) > 0.5);
}

TEST_CASE("sdm average keeps the template's UVs and drops the fits' own scalars", "[shape][average][cli]") {
  const auto dir = scratchDir("average-uvs");
  Mesh textured = sphereL2();
  std::vector<glm::vec2> uvs;
  for (const glm::vec3& p : textured.positions) uvs.push_back({0.5f + 0.5f * p.x, 0.5f + 0.5f * p.y});
  textured.texcoords.push_back(uvs);
  textured.scalars.push_back({"_ERROR", std::vector<float>(textured.vertexCount(), 0.25f)});
  textured.scalars.push_back({"_THICKNESS", std::vector<float>(textured.vertexCount(), 2.0f)});
  const auto templatePath = dir / "template.glb";
  writeMesh(textured, templatePath);
  const Mesh fit = readMesh(templatePath);  // a glTF template, as a fit of it reads back
  REQUIRE(fit.texcoords.size() == 1);
  const std::vector<glm::vec3> d = bumpField(fit.positions);
  const auto out = dir / "mean.glb";
  const CommandResult result =
      runSdm("average" +
             writeFits(dir, fit, {displaced(fit.positions, d, 1.0f), displaced(fit.positions, d, -1.0f)}) +
             " -o " + quote(out) + " --modes 1");
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  const Mesh mean = readMesh(out);
  REQUIRE(mean.texcoords.size() == 1);
  CHECK(mean.texcoords[0] == uvs);
  REQUIRE(mean.normals.size() == mean.vertexCount());
  // The mean is the sphere again: its normals point outwards.
  for (std::size_t v = 0; v < mean.vertexCount(); ++v)
    CHECK(glm::dot(mean.normals[v], glm::normalize(mean.positions[v])) > 0.9f);
  std::vector<std::string> scalars;
  for (const ScalarAttribute& s : mean.scalars) scalars.push_back(s.name);
  CHECK(scalars == std::vector<std::string>{"_THICKNESS"});
}

TEST_CASE("sdm average -o mean.obj writes the mean and says in one line that the modes are left out",
          "[shape][average][cli]") {
  const auto dir = scratchDir("average-obj");
  const Mesh sphere = sphereL2();
  const std::vector<glm::vec3> d = bumpField(sphere.positions);
  const std::string fits = writeFits(
      dir, sphere, {displaced(sphere.positions, d, 1.0f), displaced(sphere.positions, d, -1.0f)}, ".off");
  const auto out = dir / "mean.obj";
  const CommandResult result = runSdm("average" + fits + " -o " + quote(out) + " --modes 1");
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  CHECK_THAT(result.err, Catch::Contains("mean.obj cannot carry morph targets (1): left out"));
  CHECK(maxDistance(readMesh(out).positions, sphere.positions) < 1e-5);
}

TEST_CASE("sdm average --manifest averages a batch summary's ok items", "[shape][average][cli]") {
  const auto dir = scratchDir("average-manifest");
  std::filesystem::create_directories(dir / "fits");
  const Mesh sphere = sphereL2();
  const std::vector<glm::vec3> d = bumpField(sphere.positions);
  writeWithPositions(sphere, displaced(sphere.positions, d, 1.0f), dir / "fits" / "a.glb");
  writeWithPositions(sphere, displaced(sphere.positions, d, 3.0f), dir / "fits" / "b.glb");
  const Json summary = {{"items",
                         {{{"name", "a"}, {"status", "ok"}, {"output", "fits/a.glb"}},
                          {{"name", "broken"}, {"status", "failed"}, {"output", "fits/missing.glb"}},
                          {{"name", "b"}, {"status", "ok"}, {"output", (dir / "fits" / "b.glb").string()}}}}};
  writeFile(dir / "summary.json", summary.dump(2));
  const auto out = dir / "mean.glb";
  // Run from elsewhere: relative outputs are relative to the summary's folder.
  const CommandResult result = runCommand("cd / && " + shellQuote(SDM_CLI_PATH) + " average --manifest " +
                                          quote(dir / "summary.json") + " -o " + quote(out));
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  CHECK_THAT(result.err, Catch::Contains("1 of 3 items"));
  CHECK(maxDistance(readMesh(out).positions, displaced(sphere.positions, d, 2.0f)) < 1e-5);
}

TEST_CASE("sdm average counts a glTF's seam copies once: the same alignment, modes and mean as without them",
          "[shape][average][cli]") {
  const auto dir = scratchDir("average-seams");
  const Mesh sphere = sphereL2();
  const SeamedSphere seamed = seamedSphere(sphere);
  REQUIRE(seamed.mesh.vertexCount() > sphere.vertexCount() + 30);
  const std::vector<std::vector<glm::vec3>> shapes = posedShapes(sphere.positions);
  std::vector<std::vector<glm::vec3>> seamedShapes;
  for (const auto& shape : shapes) {
    std::vector<glm::vec3> copy;
    for (std::uint32_t v : seamed.copyOf) copy.push_back(shape[v]);
    seamedShapes.push_back(std::move(copy));
  }
  auto average = [&](const std::string& name, const Mesh& mesh, const std::vector<std::vector<glm::vec3>>& fits) {
    std::filesystem::create_directories(dir / name);
    const auto out = dir / name / "mean.glb";
    const auto reportPath = dir / name / "mean.json";
    const CommandResult result = runSdm("average" + writeFits(dir / name, mesh, fits) + " -o " + quote(out) +
                                        " --align similarity --modes 3 --report " + quote(reportPath));
    INFO(result.err);
    REQUIRE(result.exitCode == 0);
    return std::pair(Json::parse(readFile(reportPath)), readMesh(out));
  };
  const auto [plainReport, plainMean] = average("plain", sphere, shapes);
  const auto [seamReport, seamMean] = average("seamed", seamed.mesh, seamedShapes);
  CHECK(seamReport["points"] == sphere.vertexCount());
  CHECK(seamReport["vertices"] == seamed.mesh.vertexCount());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Json& a = plainReport["inputs"][i];
    const Json& b = seamReport["inputs"][i];
    INFO("input " << i);
    CHECK(double(b["transform"]["scale"]) == Approx(double(a["transform"]["scale"])).epsilon(1e-9));
    for (int row = 0; row < 3; ++row) {
      CHECK(double(b["transform"]["translation"][row]) == Approx(double(a["transform"]["translation"][row])).margin(1e-9));
      for (int column = 0; column < 3; ++column)
        CHECK(double(b["transform"]["rotation"][row][column]) ==
              Approx(double(a["transform"]["rotation"][row][column])).margin(1e-9));
    }
    for (std::size_t k = 0; k < 3; ++k)
      CHECK(double(b["coefficients"][k]) == Approx(double(a["coefficients"][k])).margin(1e-6));
  }
  for (std::size_t k = 0; k < 3; ++k)
    CHECK(double(seamReport["modes"][k]["variance_share"]) == Approx(double(plainReport["modes"][k]["variance_share"])).margin(1e-9));
  for (std::size_t v = 0; v < seamed.copyOf.size(); ++v)
    REQUIRE(glm::distance(seamMean.positions[v], plainMean.positions[seamed.copyOf[v]]) < 1e-6f);
}
