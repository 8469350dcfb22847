// The target's sphere map computed beside the learning: it equals the map computed on the fit's
// thread, and a fit stopped while it waits (a timeout, Ctrl-C) stops the map too.
#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>

#include "fit/target_map_beside.h"
#include "io/mesh_io.h"
#include "mesh/weld.h"
#include "support/test_support.h"

namespace sdm {
namespace {

struct Stopped : std::runtime_error {
  Stopped() : std::runtime_error("stopped") {}
};

// Counts the steps it hears and throws at the `stopAt`-th (0: never).
class StoppingSink final : public ProgressSink {
 public:
  explicit StoppingSink(int stopAt) : stopAt_(stopAt) {}
  void step(const std::string&, double, double, const char*) override {
    if (++steps == stopAt_) throw Stopped();
  }
  void done(const std::string&) override {}
  int steps = 0;

 private:
  int stopAt_;
};

// The cow is not star-shaped about its centroid: its map is the progressive embedding, which takes
// many wait periods (hundreds of milliseconds).
TargetSurface cowTarget() {
  const WeldedMesh cow = weld(readMesh(test::assetPath("cow.off")));
  return TargetSurface(cow.positions, cow.triangles);
}

TEST_CASE("the sphere map computed beside equals the one computed on the fit's thread", "[fit]") {
  const TargetSurface target = cowTarget();
  StoppingSink quiet(0);
  TargetMapBeside beside(target, true), here(target, false);
  const TargetSphereMap a = beside.get(quiet), b = here.get(quiet);
  REQUIRE_FALSE(a.radial);
  REQUIRE(a.sphere == b.sphere);
}

TEST_CASE("a fit stopped while it waits for the sphere map stops the map and keeps the sink's exception", "[fit]") {
  const TargetSurface target = cowTarget();
  StoppingSink stopping(2);
  TargetMapBeside beside(target, true);
  REQUIRE_THROWS_AS(beside.get(stopping), Stopped);
  CHECK(stopping.steps == 2);
}

}  // namespace
}  // namespace sdm
