// The bad-input corpus: every broken file is refused with one line naming the file and the
// problem, exit code 2, no crash and no output file.
#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>

#include "support/test_support.h"

using namespace sdm::test;

namespace {

struct BadFile {
  std::string name;      // file name; its extension picks the reader
  std::string contents;  // bytes
  std::string phrase;    // what the one-line message must say
};

std::string binaryStlDeclaring(std::uint32_t triangles, std::size_t present) {
  std::string bytes(80, ' ');
  bytes.append(reinterpret_cast<const char*>(&triangles), 4);
  bytes.append(present * 50, '\0');
  return bytes;
}

const char* kOctahedronOff =
    "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
    "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";

std::vector<BadFile> unreadableFiles() {
  std::string plyHeader =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  return {
      {"empty.off", "", "empty"},
      {"mesh.xyz", "whatever", "unknown mesh format"},
      {"truncated.stl", binaryStlDeclaring(10, 2), "10 triangles"},
      {"truncated.ply", plyHeader + std::string(20, '\0'), "ends"},
      {"counts.off", "OFF\n8 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "8 vertices"},
      {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "7"},
      {"huge.off", "OFF\n2147483648 1 0\n0 0 0\n", "2147483648"},
      {"huge.ply", "ply\nformat ascii 1.0\nelement vertex 2147483648\nproperty float x\nproperty float y\n"
                   "property float z\nend_header\n0 0 0\n", "2147483648"},
      {"malformed.obj", "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n", "zero"},
      {"nogeometry.gltf", R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{}]})", "triangle"},
      {"missingbuffer.gltf",
       R"({"asset":{"version":"2.0"},"buffers":[{"uri":"absent.bin","byteLength":36}],"bufferViews":[{"buffer":0,"byteLength":36}],)"
       R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)"
       R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0})",
       "absent.bin"},
      {"malformed.gltf", "{\"asset\": {\"version\": \"2.0\"", "gltf"},
  };
}

void expectOneLineRefusal(const CommandResult& result, const std::string& file, const std::string& phrase) {
  INFO("stderr: " << result.err);
  CHECK(result.exitCode == 2);
  REQUIRE(!result.err.empty());
  CHECK(result.err.back() == '\n');
  CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
  CHECK_THAT(result.err, Catch::Contains(file));
  CHECK_THAT(result.err, Catch::Contains(phrase, Catch::CaseSensitive::No));
}

}  // namespace

TEST_CASE("unreadable files are refused with one line and exit 2", "[cli][bad-input]") {
  const auto dir = scratchDir("bad-input");
  for (const BadFile& bad : unreadableFiles()) {
    SECTION(bad.name) {
      const auto path = dir / bad.name;
      writeFile(path, bad.contents);
      const auto output = dir / (bad.name + ".out.glb");
      expectOneLineRefusal(runSdm("info " + shellQuote(path.string())), bad.name, bad.phrase);
      expectOneLineRefusal(runSdm("convert " + shellQuote(path.string()) + " " + shellQuote(output.string())), bad.name,
                           bad.phrase);
      CHECK_FALSE(std::filesystem::exists(output));
      CHECK(readFile(path) == bad.contents);  // inputs are never touched
    }
  }
}

TEST_CASE("a truncated GLB is refused", "[cli][bad-input]") {
  const auto dir = scratchDir("bad-glb");
  const auto good = dir / "sphere.glb";
  REQUIRE(runSdm("primitive sphere:L2 -o " + shellQuote(good.string())).exitCode == 0);
  const std::string bytes = readFile(good);
  const auto cut = dir / "cut.glb";
  writeFile(cut, bytes.substr(0, bytes.size() / 2));
  expectOneLineRefusal(runSdm("info " + shellQuote(cut.string())), "cut.glb", "truncated");
}

TEST_CASE("readable meshes that cannot be templates: info --role template names the reason and exits 2", "[cli][bad-input]") {
  const auto dir = scratchDir("unfittable");
  struct Case {
    std::string name, contents, phrase;
  };
  const std::vector<Case> cases = {
      {"open.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n", "open mesh"},
      {"nan.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 nan 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n", "non-finite"},
      {"inf.off", "OFF\n4 4 0\n0 0 0\ninf 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n", "non-finite"},
      {"nonmanifold.off",
       "OFF\n5 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 -1 0\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 1 4\n", "non-manifold edge"},
      {"degenerate.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n2 0 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n", "degenerate"},
  };
  for (const Case& c : cases) {
    SECTION(c.name) {
      const auto path = dir / c.name;
      writeFile(path, c.contents);
      const CommandResult result = runSdm("info --role template " + shellQuote(path.string()));
      CHECK(result.exitCode == 2);
      CHECK_THAT(result.out, Catch::Contains("as template      no"));
      expectOneLineRefusal(result, c.name, c.phrase);
    }
  }
  SECTION("two components") {
    const auto path = dir / "two.off";
    writeFile(path,
              "OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 0 0\n6 0 0\n5 1 0\n5 0 1\n"
              "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 4 6 5\n3 4 5 7\n3 5 6 7\n3 4 7 6\n");
    expectOneLineRefusal(runSdm("info --role template " + shellQuote(path.string())), "two.off", "more than one component");
  }
  SECTION("genus 1: CGAL's knot1") {
    expectOneLineRefusal(runSdm("info --role template " + shellQuote(cgalMesh("knot1").string())), "knot1.off", "not genus 0");
  }
  SECTION("a good mesh is fit-able") {
    const auto path = dir / "octahedron.off";
    writeFile(path, kOctahedronOff);
    const CommandResult result = runSdm("info --role template " + shellQuote(path.string()));
    CHECK(result.exitCode == 0);
    CHECK_THAT(result.out, Catch::Contains("as template      yes"));
    CHECK_THAT(result.out, Catch::Contains("as target        yes (ready as it is)"));
  }
}

TEST_CASE("info reports both roles: an open mesh is no template but a target, a line of points neither", "[cli][bad-input]") {
  const auto dir = scratchDir("roles");
  const auto open = dir / "open.off";
  writeFile(open, "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n");
  const CommandResult result = runSdm("info " + shellQuote(open.string()));
  CHECK(result.exitCode == 0);
  CHECK_THAT(result.out, Catch::Contains("as template      no: open mesh"));
  CHECK_THAT(result.out, Catch::Contains("as target        yes (1 hole to close)"));
  CHECK(runSdm("info --role target " + shellQuote(open.string())).exitCode == 0);
  const CommandResult json = runSdm("info --json " + shellQuote(open.string()));
  CHECK_THAT(json.out, Catch::Contains("\"as_target\""));
  CHECK_THAT(json.out, Catch::Contains("\"holes\": 1"));

  const auto cloud = dir / "cloud.obj";
  writeFile(cloud, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 1\n");
  CHECK_THAT(runSdm("info " + shellQuote(cloud.string())).out,
             Catch::Contains("as target        yes (a point cloud of 5 points: normals to estimate, surface to reconstruct)"));

  const auto line = dir / "line.obj";
  writeFile(line, "v 0 0 0\nv 1 1 1\nv 2 2 2\nv 3 3 3\nv 4 4 4\n");
  expectOneLineRefusal(runSdm("info " + shellQuote(line.string())), "line.obj", "has all its points on one line (nothing to fit)");
}

TEST_CASE("fit refuses a target with nothing to fit in one line and writes nothing", "[cli][bad-input]") {
  const auto dir = scratchDir("nothing-to-fit");
  struct Case {
    std::string name, contents, phrase;
  };
  const std::vector<Case> cases = {
      {"empty.obj", "", "no finite point"},
      {"nan.obj", "v nan 0 0\nv 0 nan 0\nv 0 0 nan\nv nan nan nan\n", "no finite point"},
      {"line.obj", "v 0 0 0\nv 1 2 3\nv 2 4 6\nv 3 6 9\nv 4 8 12\n", "all its points on one line"},
      {"three.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "has only 3 distinct finite points"},
  };
  for (const Case& c : cases) {
    SECTION(c.name) {
      writeFile(dir / c.name, c.contents);
      const auto output = dir / (c.name + ".glb");
      const CommandResult result = runSdm("fit sphere:L1 " + shellQuote((dir / c.name).string()) + " -o " + shellQuote(output.string()));
      CHECK(result.exitCode == 2);
      CHECK_FALSE(std::filesystem::exists(output));
      if (c.name != "empty.obj") expectOneLineRefusal(result, c.name, c.phrase);
      else CHECK_THAT(result.err, Catch::Contains("empty.obj"));
    }
  }
}

TEST_CASE("outputs never overwrite inputs", "[cli][bad-input]") {
  const auto dir = scratchDir("overwrite");
  const auto path = dir / "octahedron.off";
  writeFile(path, kOctahedronOff);
  const CommandResult result = runSdm("convert " + shellQuote(path.string()) + " " + shellQuote(path.string()));
  CHECK(result.exitCode == 2);
  CHECK_THAT(result.err, Catch::Contains("overwrite"));
  CHECK(readFile(path) == kOctahedronOff);
}
