// `sdm eval` end to end: a report on good input (exit 0, whatever the figures), one line and
// exit 2 on input it cannot use.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>

#include "io/mesh_io.h"
#include "primitives/primitives.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;

namespace {

void expectOneLineRefusal(const CommandResult& result, const std::string& phrase) {
  INFO("stdout: " << result.out << "\nstderr: " << result.err);
  CHECK(result.exitCode == 2);
  REQUIRE(!result.err.empty());
  CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
  CHECK(result.err.find(phrase) != std::string::npos);
}

struct Files {
  std::filesystem::path dir = scratchDir("eval-cli");
  std::string sphere = (dir / "sphere.off").string();
  std::string small = (dir / "small.off").string();
  std::string open = (dir / "open.off").string();
  Files() {
    writeMesh(makePrimitive(parsePrimitiveSpec("sphere:L2")), sphere);
    writeMesh(makePrimitive(parsePrimitiveSpec("sphere:L1")), small);
    writeFile(open, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  }
};

}  // namespace

TEST_CASE("sdm eval reports as JSON and as a table", "[eval][cli]") {
  const Files files;
  const CommandResult json = runSdm("eval " + shellQuote(files.sphere) + " --target sphere:L2 --json --samples 2000");
  INFO("stderr: " << json.err);
  REQUIRE(json.exitCode == 0);
  const nlohmann::json report = nlohmann::json::parse(json.out);
  CHECK(report["flipped_faces"] == 0);
  CHECK(report["self_intersecting_pairs"] == 0);
  CHECK(report["coverage"] == 1.0);
  CHECK(report["distortion"].is_null());

  const CommandResult text =
      runSdm("eval " + shellQuote(files.sphere) + " --target sphere:L2 --source " + shellQuote(files.sphere) + " --samples 2000");
  REQUIRE(text.exitCode == 0);
  CHECK(text.out.find("coverage") != std::string::npos);
  CHECK(text.out.find("conformal ratio") != std::string::npos);
}

TEST_CASE("sdm eval refuses input it cannot use, with one line and exit 2", "[eval][cli]") {
  const Files files;
  const std::string mesh = shellQuote(files.sphere);
  expectOneLineRefusal(runSdm("eval " + mesh + " --target " + shellQuote((files.dir / "absent.off").string())), "absent.off");
  // An open target is measured against its data (docs/targets.md); one with nothing to fit is refused.
  writeFile(files.dir / "line.obj", "v 0 0 0\nv 1 1 1\nv 2 2 2\nv 3 3 3\n");
  expectOneLineRefusal(runSdm("eval " + mesh + " --target " + shellQuote((files.dir / "line.obj").string())), "on one line");
  expectOneLineRefusal(runSdm("eval " + mesh + " --target sphere:L=x"), "sphere:L=x");
  expectOneLineRefusal(runSdm("eval " + mesh + " --target sphere --source " + shellQuote(files.small)),
                       "not the same mesh as " + files.sphere + " (42 vs 162 vertices)");
  expectOneLineRefusal(runSdm("eval " + shellQuote((files.dir / "absent.ply").string()) + " --target sphere"), "absent.ply");
  expectOneLineRefusal(runSdm("eval " + mesh), "--target");
}

TEST_CASE("sdm eval measures against an open target's data", "[eval][cli]") {
  const Files files;
  const auto open = files.dir / "open-tetrahedron.off";  // a tetrahedron without its base
  writeFile(open, "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n");
  const CommandResult r = runSdm("eval " + shellQuote(files.sphere) + " --target " + shellQuote(open.string()) + " --json --samples 1000");
  INFO("stderr: " << r.err);
  REQUIRE(r.exitCode == 0);
  const nlohmann::json report = nlohmann::json::parse(r.out);
  CHECK(report["measured_against"] == "data");
  CHECK(report.contains("vertices_without_data"));
}

TEST_CASE("sdm eval --list-defects names the flipped faces and the crossing pairs", "[eval][cli]") {
  const Files files;
  // sphere:L2 with face 7 turned over: the one flipped face.
  Mesh turned = makePrimitive(parsePrimitiveSpec("sphere:L2"));
  std::swap(turned.triangles[7].y, turned.triangles[7].z);
  const std::string turnedPath = (files.dir / "turned.off").string();
  writeMesh(turned, turnedPath);
  const CommandResult json = runSdm("eval " + shellQuote(turnedPath) + " --target sphere:L2 --json --samples 100 --list-defects");
  INFO("stderr: " << json.err);
  REQUIRE(json.exitCode == 0);
  const nlohmann::json report = nlohmann::json::parse(json.out);
  CHECK(report["flipped_face_list"] == nlohmann::json::array({7}));
  CHECK(report["self_intersecting_pair_list"].empty());
  // Two triangles through each other: faces 0 and 1 cross.
  const std::string crossPath = (files.dir / "cross.off").string();
  writeFile(crossPath, "OFF\n6 2 0\n-1 0 0\n1 0 0\n0 1 0\n0 0.5 -1\n0 0.5 1\n0 -1 0\n3 0 1 2\n3 3 4 5\n");
  const CommandResult text = runSdm("eval " + shellQuote(crossPath) + " --target sphere:L2 --samples 100 --list-defects");
  REQUIRE(text.exitCode == 0);
  CHECK(text.out.find("crossing pair list   0/1") != std::string::npos);
  // Without the flag the lists stay out of the JSON (they can be long).
  const CommandResult plain = runSdm("eval " + shellQuote(turnedPath) + " --target sphere:L2 --json --samples 100");
  CHECK(!nlohmann::json::parse(plain.out).contains("flipped_face_list"));
}
