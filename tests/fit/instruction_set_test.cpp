// A fit's bytes do not depend on the instruction set of the machine: not on the one Embree picks
// (SSE2 up to AVX-512; its closest-point and ray answers are made order- and rounding-independent
// in geometry/triangle_scene.cpp), nor on the FMA variants of exp, log, pow and sin that glibc
// picks. SDM_EMBREE_CONFIG passes "max_isa=..." to Embree's device; GLIBC_TUNABLES turns glibc's
// use of AVX2 and FMA off.
#include <catch2/catch.hpp>

#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;

namespace {

std::string fitBytes(const std::string& environment, const std::string& fitArguments, const std::filesystem::path& output) {
  const CommandResult run = runCommand(environment + " " + shellQuote(SDM_CLI_PATH) + " fit " + fitArguments +
                                       " --seed 3 -o " + shellQuote(output.string()));
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  return readFile(output);
}

}  // namespace

TEST_CASE("a fit comes out the same on every instruction set Embree and glibc run with", "[fit]") {
  const auto dir = scratchDir("instruction-set");
  const std::string cow = shellQuote(assetPath("cow.off").string());
  // Onto a mesh (rays for foldovers, feature sizes and coverage, closest points for the lift) and
  // a mesh template onto a primitive (its own sphere map and placement).
  for (const std::string& arguments : {"sphere:L3 " + cow, cow + " sphere:L3"}) {
    INFO(arguments);
    const std::string widest = fitBytes("env", arguments, dir / "widest.glb");
    CHECK(fitBytes("SDM_EMBREE_CONFIG=max_isa=avx2", arguments, dir / "avx2.glb") == widest);
    CHECK(fitBytes("SDM_EMBREE_CONFIG=max_isa=sse2 GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA", arguments,
                   dir / "sse2.glb") == widest);
  }
}
