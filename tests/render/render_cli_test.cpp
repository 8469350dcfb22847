// `sdm render` through the command line: sizes, colourings, and refusals that leave no file.
#include <catch2/catch.hpp>

#include <algorithm>

#include "picture_checks.h"
#include "primitives/primitives.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;

namespace {

// A unit octahedron; `reversed` faces wound the wrong way.
std::string octahedronOff(std::initializer_list<int> reversed = {}) {
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  std::string text = "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n";
  for (int f = 0; f < 8; ++f) {
    const bool flip = std::find(reversed.begin(), reversed.end(), f) != reversed.end();
    const int* v = faces[f];
    text += "3 " + std::to_string(v[0]) + " " + std::to_string(flip ? v[2] : v[1]) + " " + std::to_string(flip ? v[1] : v[2]) + "\n";
  }
  return text;
}

void expectRefusal(const CommandResult& result, const std::string& phrase) {
  INFO("stderr: " << result.err);
  CHECK(result.exitCode == 2);
  CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
  CHECK_THAT(result.err, Catch::Contains(phrase));
}

}  // namespace

TEST_CASE("sdm render writes N views of the given size in one PNG", "[render][cli]") {
  const auto dir = scratchDir("render-views");
  const auto png = dir / "sphere.png";
  const CommandResult result = runSdm("render sphere:L2 --target ellipsoid:L2 --views 3 --size 64 -o " + shellQuote(png.string()));
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  const PngHeader header = pngHeader(readFile(png));
  CHECK(header.signature);
  CHECK(header.width == 3 * 64);
  CHECK(header.height == 64);
  const Image image = readPng(png);
  CHECK(pixelsWhere(image, [](glm::vec3 c) { return !isBackground(c); }).count > 3 * 64 * 64 / 10);

  // Six views wrap into two rows of three.
  const CommandResult six = runSdm("render sphere:L1 --views 6 --size 32 -o " + shellQuote(png.string()));
  REQUIRE(six.exitCode == 0);
  CHECK(pngHeader(readFile(png)).width == 3 * 32);
  CHECK(pngHeader(readFile(png)).height == 2 * 32);
}

TEST_CASE("sdm render colours by error, labels and flips, each with its legend", "[render][cli]") {
  const auto dir = scratchDir("render-colours");
  const auto png = dir / "fit.png";
  for (const std::string colour : {"error", "labels", "flips"}) {
    SECTION(colour) {
      const CommandResult result = runSdm("render ellipsoid:L3 --target sphere:L3 --color " + colour +
                                          " --views 2 --size 128 -o " + shellQuote(png.string()));
      INFO(result.err);
      REQUIRE(result.exitCode == 0);
      const PngHeader header = pngHeader(readFile(png));
      CHECK(header.signature);
      CHECK(header.width == 256);
      CHECK(header.height > 128);  // the legend strip underneath
      const Image image = readPng(png);
      CHECK(pixelsWhere(image, [](glm::vec3 c) { return !isBackground(c); }).count > 2000);
    }
  }
}

TEST_CASE("sdm render --color flips shows reversed faces red, and only those", "[render][cli]") {
  const auto dir = scratchDir("render-flips");
  writeFile(dir / "good.off", octahedronOff());
  writeFile(dir / "bad.off", octahedronOff({0, 1, 2, 3}));  // the whole upper half reversed
  // The octahedron's upper half: open, so no template, but a target (prepared as sdm fit does).
  writeFile(dir / "upper.off", "OFF\n5 4 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n");
  const auto png = dir / "flips.png";
  const auto run = [&](const std::string& mesh, const std::string& target) {
    const CommandResult result = runSdm("render " + shellQuote((dir / mesh).string()) + " --target " +
                                        shellQuote((dir / target).string()) + " --color flips --views 1 --size 100 --up z -o " +
                                        shellQuote(png.string()));
    INFO(result.err);
    REQUIRE(result.exitCode == 0);
    const Image image = readPng(png);
    // The view alone, without the legend strip (whose swatch is red too).
    Image view(100, 100, glm::vec3(1.0f));
    for (int y = 0; y < 100; ++y)
      for (int x = 0; x < 100; ++x) view.set(x, y, image.get(x, y));
    return pixelsWhere(view, isRed);
  };
  for (const char* target : {"good.off", "upper.off"}) {
    INFO(target);
    CHECK(run("good.off", target).count == 0);
    const PixelBox red = run("bad.off", target);
    CHECK(red.count > 500);
    CHECK(red.y1 < 50);  // front view, z up: the reversed upper half is the top of the picture
  }
}

TEST_CASE("sdm render measures against a cloud without normals, as sdm fit takes it", "[render][cli]") {
  const auto dir = scratchDir("render-scans");
  const auto png = dir / "picture.png";
  // A sphere's vertices as a PLY cloud without normals: the preparation estimates them.
  const Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L3"));
  std::string ply = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(sphere.vertexCount()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const glm::vec3& p : sphere.positions) ply += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  writeFile(dir / "points.ply", ply);
  const CommandResult result = runSdm("render sphere:L3 --target " + shellQuote((dir / "points.ply").string()) +
                                      " --color error --views 1 --size 64 -o " + shellQuote(png.string()));
  INFO(result.err);
  CHECK(result.exitCode == 0);
  CHECK(std::filesystem::file_size(png) > 0);
}

TEST_CASE("sdm render --color support shows where the mesh lies over no data", "[render][cli]") {
  // The target is the octahedron's upper half only: every vertex but the lowest lies on data, so
  // the picture is dark violet (viridis' low end) above the equator and turns green, then yellow,
  // towards the bottom.
  const auto dir = scratchDir("render-support");
  writeFile(dir / "mesh.off", octahedronOff());
  writeFile(dir / "upper.off", "OFF\n5 4 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n");
  const auto png = dir / "support.png";
  const CommandResult result = runSdm("render " + shellQuote((dir / "mesh.off").string()) + " --target " +
                                      shellQuote((dir / "upper.off").string()) +
                                      " --color support --views 1 --size 100 --up z -o " + shellQuote(png.string()));
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  const Image image = readPng(png);
  // The view's top and bottom 40 rows: the equator runs across the middle of the 100-pixel view.
  Image upper(100, 40, glm::vec3(1.0f)), lower(100, 40, glm::vec3(1.0f));
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 100; ++x) upper.set(x, y, image.get(x, y)), lower.set(x, y, image.get(x, y + 60));
  const auto beyondViolet = [](glm::vec3 c) {  // green or yellow: a bright green channel, not grey
    return c.y > 0.35f && std::max({c.x, c.y, c.z}) - std::min({c.x, c.y, c.z}) > 0.2f;
  };
  const auto drawn = [](glm::vec3 c) { return !isBackground(c); };
  REQUIRE(pixelsWhere(upper, drawn).count > 300);
  CHECK(pixelsWhere(upper, beyondViolet).count == 0);
  CHECK(pixelsWhere(lower, beyondViolet).count > 300);
}

TEST_CASE("sdm render --up auto stands primitives along z and mesh files along y", "[render][cli]") {
  const auto dir = scratchDir("render-up");
  const auto file = dir / "humanoid.obj", png = dir / "up.png";
  REQUIRE(runSdm("primitive humanoid:res=24 -o " + shellQuote(file.string())).exitCode == 0);
  // The silhouette's height over its width in the front view.
  const auto aspect = [&](const std::string& arguments) {
    const CommandResult result = runSdm("render " + arguments + " --views 1 --size 128 -o " + shellQuote(png.string()));
    INFO(result.err);
    REQUIRE(result.exitCode == 0);
    const PixelBox drawn = pixelsWhere(readPng(png), [](glm::vec3 c) { return !isBackground(c); });
    return double(drawn.y1 - drawn.y0 + 1) / double(drawn.x1 - drawn.x0 + 1);
  };
  CHECK(aspect("humanoid:res=24") > 1.1);                                  // standing: z up
  CHECK(aspect("humanoid:res=24 --up y") < 0.9);                           // lying
  CHECK(aspect(shellQuote(file.string())) < 0.9);                          // a file: y up
  CHECK(aspect(shellQuote(file.string()) + " --up z") > 1.1);
  CHECK(aspect(shellQuote(file.string()) + " --target humanoid:res=24") > 1.1);  // the target's frame
}

TEST_CASE("sdm render refuses bad input with one line, exit 2 and no picture", "[render][cli][bad-input]") {
  const auto dir = scratchDir("render-bad");
  const auto png = dir / "out.png";
  const std::string out = " -o " + shellQuote(png.string());
  writeFile(dir / "octahedron.off", octahedronOff());
  const std::string mesh = shellQuote((dir / "octahedron.off").string());
  expectRefusal(runSdm("render " + mesh + " --color error" + out), "needs --target");
  expectRefusal(runSdm("render " + mesh + " --color labels" + out), "needs --target");
  expectRefusal(runSdm("render " + mesh + " --color flips" + out), "needs --target");
  expectRefusal(runSdm("render " + mesh + " --color rainbow" + out), "rainbow");
  expectRefusal(runSdm("render " + mesh + " --views 7" + out), "--views");
  expectRefusal(runSdm("render " + mesh + " --size 4" + out), "--size");
  expectRefusal(runSdm("render " + mesh + " --up w" + out), "--up");
  expectRefusal(runSdm("render " + mesh + " --views 4 --size 8192" + out), "million pixels");
  expectRefusal(runSdm("render " + shellQuote((dir / "absent.off").string()) + out), "absent.off");
  expectRefusal(runSdm("render " + mesh + " --target " + shellQuote((dir / "absent.off").string()) + out), "absent.off");
  expectRefusal(runSdm("render sphere:L9000" + out), "sphere");
  expectRefusal(runSdm("render " + mesh + " -o " + shellQuote((dir / "out.ply").string())), "name the file .png");
  writeFile(dir / "empty.off", "");
  expectRefusal(runSdm("render " + shellQuote((dir / "empty.off").string()) + out), "empty.off");
  CHECK_FALSE(std::filesystem::exists(png));
  CHECK_FALSE(std::filesystem::exists(dir / "out.ply"));
  // Nothing half-written lies around either.
  for (const auto& entry : std::filesystem::directory_iterator(dir)) CHECK(entry.path().extension() == ".off");
}
