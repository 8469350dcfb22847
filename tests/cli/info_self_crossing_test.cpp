// `sdm info` counts the pairs of faces that meet without sharing a vertex, as `sdm eval` counts a
// fit's: a closed, genus-0 surface that crosses itself is a usable template and target, but a fit
// that lies on it crosses there too, and the user sees it before fitting.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include "io/mesh_io.h"
#include "primitives/primitives.h"
#include "sphere_through_itself.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;

namespace {

nlohmann::json infoJson(const std::filesystem::path& path) {
  const CommandResult run = runSdm("info --json " + shellQuote(path.string()));
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  return nlohmann::json::parse(run.out);
}

std::size_t evalCrossings(const std::filesystem::path& path) {
  const CommandResult run = runSdm("eval --json " + shellQuote(path.string()) + " --target " + shellQuote(path.string()));
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  return nlohmann::json::parse(run.out)["self_intersecting_pairs"].get<std::size_t>();
}

}  // namespace

TEST_CASE("sdm info counts where a surface crosses itself, as sdm eval does", "[cli]") {
  const auto dir = scratchDir("info-self-crossing");
  writeMesh(makePrimitive(parsePrimitiveSpec("sphere:L2")), dir / "sphere.off");
  writeMesh(sphereThroughItself(), dir / "pushed.off");

  const nlohmann::json clean = infoJson(dir / "sphere.off");
  CHECK(clean["self_intersecting_pairs"] == 0);
  const nlohmann::json pushed = infoJson(dir / "pushed.off");
  REQUIRE(pushed["self_intersecting_pairs"].is_number());
  const auto pairs = pushed["self_intersecting_pairs"].get<std::size_t>();
  CHECK(pairs > 0);
  CHECK(pairs == evalCrossings(dir / "pushed.off"));
  CHECK(pushed["as_template"]["usable"] == true);

  // CGAL's cow crosses itself at its tail.
  const CommandResult cow = runSdm("info " + shellQuote(assetPath("cow.off").string()));
  REQUIRE(cow.exitCode == 0);
  CHECK(cow.out.find("self-crossing    95 face pairs meet") != std::string::npos);
  CHECK(cow.out.find("--finish-sparse-at-crossings") != std::string::npos);
  CHECK(evalCrossings(assetPath("cow.off")) == 95);
}

TEST_CASE("sdm info leaves self-crossing out for a point cloud", "[cli]") {
  const auto dir = scratchDir("info-self-crossing-cloud");
  writeFile(dir / "cloud.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                               "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  const CommandResult run = runSdm("info --json " + shellQuote((dir / "cloud.ply").string()));
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  CHECK(nlohmann::json::parse(run.out)["self_intersecting_pairs"].is_null());
  const CommandResult text = runSdm("info " + shellQuote((dir / "cloud.ply").string()));
  CHECK(text.out.find("\nself-crossing") == std::string::npos);
  CHECK(text.out.find("\nas target") != std::string::npos);
}
