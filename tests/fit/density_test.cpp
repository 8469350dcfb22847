// Curvature-driven density (eq. 19) puts more vertices where the target bends.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "fit/fit_support.h"
#include "io/mesh_io.h"
#include "primitives/primitives.h"
#include "support/test_support.h"

using namespace sdm;

TEST_CASE("curvature density raises the vertex count on a bump", "[fit][density]") {
  // A sphere with a sharp bump around +z.
  Mesh bumpy = makePrimitive(parsePrimitiveSpec("sphere:L5"));
  const glm::vec3 up(0, 0, 1);
  for (glm::vec3& p : bumpy.positions) {
    const glm::vec3 d = glm::normalize(p);
    const float angle = std::acos(std::clamp(glm::dot(d, up), -1.0f, 1.0f));
    p = d * (1.0f + 0.35f * std::exp(-angle * angle / 0.02f));
  }
  bumpy.normals.clear();
  const auto dir = test::scratchDir("fit-density");
  const auto target = dir / "bumpy.off";
  writeMesh(bumpy, target);
  // Vertices near the bump's apex, where the curvature is highest.
  const glm::vec3 apex = 1.35f * up;
  auto onBump = [&](const test::FitRun& run) {
    std::size_t count = 0;
    for (const glm::vec3& p : run.outcome.positions)
      if (glm::length(p - apex) < 0.3f) ++count;
    return count;
  };
  FitOptions uniform;
  FitOptions curvature;
  // The coverage repair moves vertices onto the bump's tip under either density (it closes gaps,
  // whatever the density asked for): off, so that the count shows what the density does.
  uniform.finishCoverageRounds = curvature.finishCoverageRounds = 0;
  curvature.density = DensityMode::Curvature;
  const test::FitRun a = test::runFitJob("sphere:L3", target.string(), uniform);
  const test::FitRun b = test::runFitJob("sphere:L3", target.string(), curvature);
  INFO("uniform " << onBump(a) << ", curvature " << onBump(b));
  CHECK(onBump(b) >= onBump(a) * 5 / 4);
  CHECK(b.quality.flippedFaces == 0);
}
