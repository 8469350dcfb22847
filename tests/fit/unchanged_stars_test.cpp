// Passing over a vertex whose last try found nothing: allowed only while nothing that try read has
// moved. The memo must notice a move of the vertex's ring and a move anywhere in the box it read,
// and nothing else; and the flip repair that uses it must move the same vertices to the same
// places as one that tries every vertex.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "core/progress.h"
#include "fit/flip_repair.h"
#include "fit/lifted_sphere.h"
#include "fit/sphere_maps.h"
#include "fit/unchanged_stars.h"
#include "geometry/mesh_topology.h"
#include "io/mesh_io.h"
#include "param/spherical_atlas.h"
#include "primitives/primitives.h"
#include "support/test_support.h"

using namespace sdm;

namespace {

OutwardBox boxOf(glm::dvec3 low, glm::dvec3 high) {
  OutwardBox box;
  box.add(low);
  box.add(high);
  return box;
}

}  // namespace

TEST_CASE("an outward box holds the double points it was made of and meets what they meet", "[fit][repair]") {
  // 0.1 is not a float: the box must round it down below and up above.
  const OutwardBox box = boxOf({0.1, 0.1, 0.1}, {0.3, 0.3, 0.3});
  CHECK(double(box.low.x) <= 0.1);
  CHECK(double(box.high.z) >= 0.3);
  CHECK(box.meets(boxOf({0.3, 0.3, 0.3}, {0.4, 0.4, 0.4})));   // touching counts
  CHECK(!box.meets(boxOf({0.31, 0.0, 0.0}, {0.4, 0.4, 0.4})));  // apart in x
  CHECK(!box.meets(boxOf({0.0, 0.0, -1.0}, {1.0, 1.0, 0.05})));  // apart in z only
  OutwardBox grown = box;
  grown.add(boxOf({-1.0, 0.2, 0.2}, {-0.9, 0.2, 0.2}));
  CHECK(grown.meets(boxOf({-0.95, 0.2, 0.2}, {-0.95, 0.2, 0.2})));
  CHECK(grown.holds(glm::vec3(0.0f, 0.2f, 0.2f)));
  CHECK(!box.holds(glm::vec3(0.0f, 0.2f, 0.2f)));
}

TEST_CASE("a failed try stays unchanged until its ring moves or a move touches the box it read", "[fit][repair]") {
  UnchangedStars stars(10);
  const std::vector<std::uint32_t> ringOf0 = {1, 2, 3};
  const OutwardBox read = boxOf({0, 0, 0}, {1, 1, 1});
  CHECK(!stars.unchanged(0, ringOf0));  // never tried
  stars.failed(0, read);
  CHECK(stars.unchanged(0, ringOf0));
  stars.moved(7, boxOf({2, 2, 2}, {3, 3, 3}));  // far away, not in the ring
  CHECK(stars.unchanged(0, ringOf0));
  stars.moved(2, boxOf({5, 5, 5}, {6, 6, 6}));  // in the ring, though its box is far
  CHECK(!stars.unchanged(0, ringOf0));
  CHECK(!stars.unchanged(0, ringOf0));  // and stays changed until tried again

  stars.failed(0, read);
  stars.moved(8, boxOf({2, 2, 2}, {3, 3, 3}));
  stars.moved(9, boxOf({0.9, 0.9, 0.9}, {2, 2, 2}));  // not in the ring, but it reaches the box
  CHECK(!stars.unchanged(0, ringOf0));

  // A move before the failed try does not count against it; a later move of the vertex itself
  // forgets the try.
  stars.failed(0, read);
  CHECK(stars.unchanged(0, ringOf0));
  stars.failed(5, read);
  stars.moved(5, read);
  CHECK(!stars.unchanged(5, {}));
  CHECK(stars.unchanged(0, ringOf0) == false);  // 5 moved inside 0's box
}

TEST_CASE("the flip repair passing over unchanged stars moves what trying every star moves, on the sphere and on the target", "[fit][repair]") {
  // A level-3 icosphere lifted onto CGAL's cow through the cow's sphere map, with no relaxation:
  // far too coarse for the legs and the tail, so dozens of faces come out flipped and crossing.
  // Every third vertex is held, so that some spots cannot be mended and their tries fail again
  // and again while the repair goes on elsewhere.
  const test::CoarseLift lift("cow");
  const TargetSurface& target = lift.target;
  const SphericalAtlas& atlas = lift.atlas;
  const Mesh& sphere = lift.sphere;
  const MeshTopology& topology = lift.topology;
  const LiftedMesh& start = lift.start;

  std::vector<std::uint8_t> held(start.sphere.size(), 0);
  for (std::size_t v = 0; v < held.size(); v += 3) held[v] = 1;
  const RepairMoves moves = GENERATE(RepairMoves::onSphere, RepairMoves::onSurface);
  LiftedMesh skipping = start, trying = start;
  const FlipRepairResult a = repairFlips(atlas, topology, sphere.triangles, target, held, skipping, tuning::kFlipRepairRounds,
                                         moves, nullptr, RetriedStars::skipUnchanged);
  const FlipRepairResult b = repairFlips(atlas, topology, sphere.triangles, target, held, trying, tuning::kFlipRepairRounds,
                                         moves, nullptr, RetriedStars::tryAll);
  INFO((moves == RepairMoves::onSphere ? "on the sphere: " : "on the target: ") << "bad " << a.flippedBefore << "+" << a.intersectingBefore << " -> " << a.flippedAfter << "+" << a.intersectingAfter
              << ", moves " << a.moves << ", passed over " << a.passedOver);
  REQUIRE(a.flippedBefore + a.intersectingBefore >= 20);
  CHECK(a.moves > 20);
  CHECK(a.passedOver > 0);
  CHECK(b.passedOver == 0);
  CHECK(a.moves == b.moves);
  CHECK(a.rounds == b.rounds);
  CHECK(a.flippedAfter == b.flippedAfter);
  CHECK(a.intersectingAfter == b.intersectingAfter);
  CHECK(a.remaining == b.remaining);
  std::size_t different = 0;
  for (std::size_t v = 0; v < start.sphere.size(); ++v)
    different += skipping.sphere[v] != trying.sphere[v] || skipping.surface[v] != trying.surface[v];
  CHECK(different == 0);
}
