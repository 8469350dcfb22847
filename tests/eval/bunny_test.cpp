// A real scan-sized mesh against itself: a clean surface, fully covered, in reasonable time.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>

#include "eval/quality.h"
#include "geometry/self_intersection.h"
#include "io/mesh_io.h"
#include "mesh/weld.h"
#include "support/test_support.h"

using namespace sdm;

TEST_CASE("CGAL's bunny00 against itself: no flips, no self-intersections, full coverage", "[eval][slow]") {
  const WeldedMesh bunny = weld(readMesh(test::cgalMesh("bunny00")));
  const TargetSurface target(bunny.positions, bunny.triangles);

  const auto started = std::chrono::steady_clock::now();
  const TriangleScene scene(bunny.positions, bunny.triangles);
  const std::size_t pairs = findSelfIntersections(scene).size();
  const auto selfDone = std::chrono::steady_clock::now();
  const QualityReport r = evaluateQuality(bunny.positions, bunny.triangles, target, {}, bunny.positions);
  const auto done = std::chrono::steady_clock::now();
  const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
  std::printf("bunny00 (%zu faces): self-intersection search %.0f ms, full evaluation %.0f ms\n", r.faces,
              ms(selfDone - started), ms(done - selfDone));

  CHECK(pairs == 0);
  CHECK(r.selfIntersectingPairs == 0);
  CHECK(r.flippedFaces == 0);
  CHECK(r.coverage == 1.0);
  CHECK(r.outputToTarget.max < 1e-5 * r.targetDiagonal);
  CHECK(r.targetToOutput.max < 1e-5 * r.targetDiagonal);
  REQUIRE(r.distortion.has_value());
  CHECK(r.distortion->maxConformal == Approx(1.0));
}
