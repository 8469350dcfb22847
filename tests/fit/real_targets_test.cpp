// Real targets end to end (the real-targets issue's cases; docs/results.md has them all): an open
// scan, a point cloud without normals, a one-sided scan and an STL soup. Each fit is written, read back and
// measured against the target's data as `sdm eval` measures it. Tagged [slow].
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <fstream>

#include "eval/quality.h"
#include "fit/fit_support.h"
#include "io/mesh_io.h"
#include "primitives/primitives.h"
#include "support/test_support.h"

using namespace sdm;

namespace {

struct Measured {
  QualityReport quality;
  Mesh written;
};

// Fits sphere:L5 onto `target` (seed 1), writes the result, reads it back and measures it
// against the prepared target's data.
Measured fitAndReadBack(const std::string& target, const std::string& name) {
  FitOptions options;
  options.seed = 1;
  const test::FitRun run = test::runFitJob("sphere:L5", target, options);
  const auto path = test::scratchDir("real-targets-" + name) / "fit.glb";
  writeMesh(fittedMesh(run.prepared, run.outcome.positions), path);
  Measured m{{}, readMesh(path)};
  const LoadedTarget loaded = loadTarget(target);
  const std::optional<DataReference> data = loaded.dataReference();
  REQUIRE(data);
  QualityOptions quality;
  quality.samples = 20000;
  m.quality = evaluateQuality(m.written.positions, m.written.triangles, *loaded.proxy, quality, {}, &*data);
  return m;
}

// The targets, against the data: 0 flipped, 0 crossing, coverage >= 99.5 %, p95 <= 0.3 %
// and max <= 2 % of the diagonal; the template's face list; a _SUPPORT value on every vertex.
void checkTargets(const Measured& m, bool distances = true) {
  const QualityReport& q = m.quality;
  INFO(q.toJson().dump());
  CHECK(q.measuredAgainstData);
  CHECK(q.flippedFaces == 0);
  CHECK(q.selfIntersectingPairs == 0);
  CHECK(q.degenerateFaces == 0);
  CHECK(q.coverage >= 0.995);
  if (distances) {
    CHECK(q.outputToTarget.p95 <= 0.003 * q.targetDiagonal);
    CHECK(q.outputToTarget.max <= 0.02 * q.targetDiagonal);
  }
  CHECK(m.written.triangles == makePrimitive(parsePrimitiveSpec("sphere:L5")).triangles);
  const auto support = std::find_if(m.written.scalars.begin(), m.written.scalars.end(),
                                    [](const ScalarAttribute& s) { return s.name == "_SUPPORT"; });
  REQUIRE(support != m.written.scalars.end());
  CHECK(support->values.size() == m.written.vertexCount());
}

// bunny00's vertices as a PLY point cloud without normals.
std::string bunnyPoints() {
  const Mesh bunny = readMesh(test::cgalMesh("bunny00"));
  const auto path = test::scratchDir("real-targets-input-points") / "bunny-points.ply";
  std::ofstream out(path);
  out << "ply\nformat ascii 1.0\nelement vertex " << bunny.vertexCount()
      << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  out.precision(9);
  for (const glm::vec3& p : bunny.positions) out << p.x << " " << p.y << " " << p.z << "\n";
  return path.string();
}

}  // namespace

TEST_CASE("sphere level 5 onto CGAL's lion head, an open scan, meets the targets against its data", "[fit][slow]") {
  const Measured m = fitAndReadBack(test::cgalMesh("lion-head").string(), "lion");
  checkTargets(m);
  // The cap over the open neck follows the proxy: those vertices have no data under them.
  CHECK(m.quality.verticesWithoutData > 0);
}

TEST_CASE("sphere level 5 onto bunny00's vertices, a cloud without normals, meets the targets", "[fit][slow]") {
  const std::string cloud = bunnyPoints();
  const Measured m = fitAndReadBack(cloud, "points");
  checkTargets(m, false);
  // Measured against the clean mesh the points came from: p95 within 0.3 % of the diagonal.
  const LoadedTarget clean = loadTarget(test::cgalMesh("bunny00").string());
  QualityOptions options;
  options.samples = 20000;
  const QualityReport againstMesh = evaluateQuality(m.written.positions, m.written.triangles, *clean.proxy, options);
  INFO(againstMesh.toJson().dump());
  CHECK(againstMesh.outputToTarget.p95 <= 0.003 * againstMesh.targetDiagonal);
}

TEST_CASE("sphere level 5 onto one half of bunny00, a one-sided scan, covers its data fold-free", "[fit][slow]") {
  Mesh bunny = readMesh(test::cgalMesh("bunny00"));
  float lo = 1e9f, hi = -1e9f;
  for (const glm::vec3& p : bunny.positions) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
  const float middle = 0.5f * (lo + hi);
  std::erase_if(bunny.triangles, [&](const glm::uvec3& t) {
    return bunny.positions[t.x].x + bunny.positions[t.y].x + bunny.positions[t.z].x < 3.0f * middle;
  });
  const auto path = test::scratchDir("real-targets-input-half") / "bunny-half.off";
  writeMesh(bunny, path);
  const Measured m = fitAndReadBack(path.string(), "half");
  checkTargets(m, false);
  CHECK(m.quality.verticesWithoutData > 0);
}

TEST_CASE("sphere level 5 onto CGAL's pig, an STL soup of 17 open pieces, meets the targets against its data", "[fit][slow]") {
  // Wrapped (its pieces touch), moved onto the data, its mouth slit bridged by the wrap.
  const auto path = test::cgalMesh("bunny00").parent_path() / "pig.stl";
  REQUIRE(std::filesystem::exists(path));
  const Measured m = fitAndReadBack(path.string(), "pig");
  checkTargets(m);
}
