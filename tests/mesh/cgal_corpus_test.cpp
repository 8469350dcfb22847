// `sdm info` over CGAL's whole mesh data set: every closed genus-0 mesh is fit-able, every other
// one is refused with a reason, and the verdicts we know by construction of the files hold.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>

#include "core/errors.h"
#include "io/mesh_io.h"
#include "mesh/mesh_report.h"
#include "support/test_support.h"

using namespace sdm;

TEST_CASE("every CGAL mesh is either fit-able or refused with a reason", "[mesh][cgal]") {
  const auto folder = test::cgalMesh("bunny00").parent_path();
  std::size_t fittable = 0, refused = 0, unreadable = 0;
  std::map<std::string, std::string> verdicts;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const auto path = entry.path();
    try {
      formatFromPath(path);
    } catch (const InputError&) {
      continue;  // not a mesh file
    }
    try {
      const MeshReport report = inspectMesh(readMesh(path));
      if (report.fittable()) {
        ++fittable;
        // Fit-able means closed, manifold, connected and genus 0.
        CHECK(report.boundaryEdges == 0);
        CHECK(report.nonManifoldEdges == 0);
        CHECK(report.components == 1);
        REQUIRE(report.genus);
        CHECK(*report.genus == 0);
        verdicts[path.filename().string()] = "fit-able";
      } else {
        ++refused;
        const std::string line = firstProblemLine(report, path.filename().string());
        CHECK_FALSE(line.empty());
        CHECK(line.find('\n') == std::string::npos);
        verdicts[path.filename().string()] = report.problems.front().what;
      }
    } catch (const InputError& e) {
      ++unreadable;  // refused at reading, with its one-line message
      CHECK(std::string(e.what()).find(path.filename().string()) != std::string::npos);
      verdicts[path.filename().string()] = "unreadable";
    }
  }
  INFO(fittable << " fit-able, " << refused << " refused, " << unreadable << " unreadable");
  CHECK(fittable >= 50);
  CHECK(verdicts["bunny00.off"] == "fit-able");
  CHECK(verdicts["cow.off"] == "fit-able");
  CHECK(verdicts["camel.off"] == "fit-able");
  CHECK(verdicts["knot1.off"] == "not genus 0");
  CHECK(verdicts["elephant-with-holes.off"] == "open mesh: boundary edges");
  CHECK(verdicts["bones.off"] == "more than one component");
  CHECK(verdicts["diplodocus.off"] == "non-manifold edge");
}
