// The on-surface untangler (the paper and som methods' finish, and a point cloud's) gives the
// same result whatever the number of threads: its vertex sweeps run by colour classes, and the
// energy that steers its step size is summed in a fixed order.
#include <catch2/catch.hpp>

#include <tbb/global_control.h>

#include <random>
#include <vector>

#include "core/progress.h"
#include "fit/surface_untangler.h"
#include "primitives/primitives.h"

using namespace sdm;

namespace {

struct Untangled {
  std::vector<glm::vec3> positions;
  double energy = 0.0;
};

Untangled untangledWith(std::size_t threads) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const Mesh ellipsoid = makePrimitive(parsePrimitiveSpec("ellipsoid"));
  const TargetSurface target(ellipsoid.positions, ellipsoid.triangles, nullptr, 0, 1);
  // sphere:L5 (20,480 faces, 20 of the energy sum's blocks) on the ellipsoid, every vertex
  // nudged so that some faces start inverted.
  const Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L5"));
  const MeshTopology topology(sphere.positions.size(), sphere.triangles);
  std::mt19937 random(3);
  std::normal_distribution<float> nudge(0.0f, 0.03f);
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> hints;
  for (const glm::vec3& p : sphere.positions) {
    const TargetPoint on = target.closest(p + glm::vec3(nudge(random), nudge(random), nudge(random)));
    positions.push_back(on.point);
    hints.push_back(on.face);
  }
  const ReferenceShapes reference = referenceShapes(sphere.positions, sphere.triangles, target.area());
  const std::vector<std::uint8_t> fixed(positions.size(), 0);
  UntangleOptions options;
  options.maxSweeps = 40;
  options.relaxSweeps = 10;
  SilentProgress progress;
  const UntangleResult result = untangleOnSurface(topology, sphere.triangles, target, reference, fixed, positions, hints, options, progress);
  CHECK(result.invertedBefore > 0);
  return {positions, result.energy};
}

}  // namespace

// With the energy summed as the threads happen to split the work, the energies differ in their
// last bits (checked by hand).
TEST_CASE("the on-surface untangler gives the same positions and energy on one thread and on four", "[fit]") {
  const Untangled one = untangledWith(1), four = untangledWith(4);
  REQUIRE(one.positions.size() == four.positions.size());
  std::size_t differ = 0;
  for (std::size_t v = 0; v < one.positions.size(); ++v) differ += one.positions[v] != four.positions[v];
  CHECK(differ == 0);
  CHECK(one.energy == four.energy);
}
