// `sdm fit --finish-sparse-at-crossings`: the finish asks for few template vertices where the
// target crosses itself. The report says how many target vertices that touched, the fit keeps its
// template's faces, and a method without the finish refuses the flag.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

#include "io/mesh_io.h"
#include "primitives/primitives.h"
#include "sphere_through_itself.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;

namespace {

nlohmann::json fitReport(const std::filesystem::path& dir, const std::string& target, const std::string& extra) {
  const auto out = dir / "fit.off", report = dir / "report.json";
  const CommandResult run = runSdm("fit sphere:L2 " + shellQuote(target) + " -o " + shellQuote(out.string()) +
                                   " --report " + shellQuote(report.string()) + " --threads 1 " + extra);
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  CHECK(readMesh(out).triangles == makePrimitive(parsePrimitiveSpec("sphere:L2")).triangles);
  std::ifstream in(report);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("sdm fit --finish-sparse-at-crossings thins the template out where the target crosses itself", "[cli]") {
  const auto dir = scratchDir("sparse-at-crossings");
  const Mesh pushedSphere = sphereThroughItself();
  writeMesh(makePrimitive(parsePrimitiveSpec("sphere:L2")), dir / "sphere.off");
  writeMesh(pushedSphere, dir / "pushed.off");

  const nlohmann::json pushed = fitReport(dir, (dir / "pushed.off").string(), "--finish-sparse-at-crossings");
  REQUIRE(pushed["finish"]["sparse_at_crossings"]["target_vertices"].is_number());
  const auto touched = pushed["finish"]["sparse_at_crossings"]["target_vertices"].get<std::size_t>();
  CHECK(touched > 0);
  CHECK(touched < pushedSphere.positions.size());

  // A target that crosses nowhere: nothing to thin out.
  const nlohmann::json clean = fitReport(dir, (dir / "sphere.off").string(), "--finish-sparse-at-crossings");
  CHECK(clean["finish"]["sparse_at_crossings"]["target_vertices"] == 0);
  // Without the flag the report has no such entry.
  const nlohmann::json plain = fitReport(dir, (dir / "pushed.off").string(), "");
  CHECK(!plain["finish"].contains("sparse_at_crossings"));

  const CommandResult paper = runSdm("fit sphere:L2 " + shellQuote((dir / "pushed.off").string()) + " -o " +
                                     shellQuote((dir / "paper.off").string()) + " --method paper --finish-sparse-at-crossings");
  CHECK(paper.exitCode == 2);
  CHECK(paper.err.find("--finish-sparse-at-crossings acts in the fold-free finish") != std::string::npos);
  CHECK(!std::filesystem::exists(dir / "paper.off"));
}
