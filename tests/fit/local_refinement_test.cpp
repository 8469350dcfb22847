// The finish's local refinement: around given bad faces the reference triangles shrink and the
// vertices within a few rings relax on the sphere. It must draw vertices in (smaller faces at the
// bad ones), leave every vertex beyond the rings where it was, and keep every face positive.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <set>
#include <tuple>

#include "core/progress.h"
#include "fit/lifted_sphere.h"
#include "fit/local_refinement.h"
#include "param/sphere_embedding.h"
#include "primitives/primitives.h"

using namespace sdm;

namespace {

double sphericalArea(const LiftedMesh& mesh, const glm::uvec3& t) {
  return 0.5 * glm::length(glm::cross(mesh.sphere[t.y] - mesh.sphere[t.x], mesh.sphere[t.z] - mesh.sphere[t.x]));
}

}  // namespace

TEST_CASE("local refinement shrinks the faces around bad ones and holds the rest", "[fit][repair]") {
  // Target: an ellipsoid, mapped to the sphere radially (one-to-one: it is star-shaped).
  const Mesh target = makePrimitive(parsePrimitiveSpec("ellipsoid"));
  const SphericalAtlas atlas(target.positions, target.normals, target.triangles, test::radialSphere(target.positions));
  double targetArea = 0.0;
  for (const glm::uvec3& t : target.triangles)
    targetArea += 0.5 * glm::length(glm::cross(target.positions[t.y] - target.positions[t.x], target.positions[t.z] - target.positions[t.x]));

  // Template: a level-3 icosphere on the same sphere, lifted onto the ellipsoid.
  const Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L3"));
  const MeshTopology topology(sphere.positions.size(), sphere.triangles);
  LiftedMesh mesh = test::liftedOnto(atlas, test::radialSphere(sphere.positions));
  const ReferenceShapes reference = referenceShapes(sphere.positions, sphere.triangles, targetArea);

  const std::uint32_t centre = 0;
  const auto bad = topology.faces(centre);
  const std::vector<std::uint32_t> badFaces(bad.begin(), bad.end());
  double before = 0.0;
  for (std::uint32_t f : badFaces) before += sphericalArea(mesh, sphere.triangles[f]);
  const LiftedMesh start = mesh;

  LocalRefinement refinement;
  refinement.rings = 3;
  refinement.shrink = 0.25;
  SilentProgress progress;
  const std::vector<std::uint8_t> moved =
      refineAround(atlas, topology, sphere.triangles, reference, badFaces, {}, refinement, LiftedRelaxOptions{}, mesh, progress);

  double after = 0.0;
  for (std::uint32_t f : badFaces) after += sphericalArea(mesh, sphere.triangles[f]);
  INFO("area of the bad faces on the sphere: " << before << " -> " << after);
  CHECK(after < 0.7 * before);
  CHECK(countInvertedOnSphere(mesh.sphere, sphere.triangles) == 0);
  std::size_t free = 0;
  for (std::size_t v = 0; v < mesh.sphere.size(); ++v) {
    free += moved[v];
    if (!moved[v]) REQUIRE(mesh.sphere[v] == start.sphere[v]);
  }
  // The centre, its first two rings, and nothing else.
  CHECK(moved[centre] == 1);
  CHECK(free > topology.ring(centre).size());
  CHECK(free < mesh.sphere.size() / 4);
  // Still on the target.
  for (std::size_t v = 0; v < mesh.sphere.size(); ++v)
    REQUIRE(glm::length(mesh.surface[v] - atlas.lift(atlas.locate(mesh.sphere[v], mesh.at[v].face))) < 1e-9);
}

TEST_CASE("the finish's refinement passes try every region, shrink and sweep count once", "[fit][repair]") {
  std::set<std::tuple<int, double, int>> tried;
  std::set<int> rings, sweeps;
  std::set<double> shrinks;
  for (int pass = 0; pass < tuning::kRefinePasses; ++pass) {
    const LocalRefinement local = refinementForPass(pass);
    tried.insert({local.rings, local.shrink, local.sweeps});
    rings.insert(local.rings), shrinks.insert(local.shrink), sweeps.insert(local.sweeps);
    CHECK(local.rings >= tuning::kRefineRings);
    CHECK(local.shrink > 0.0);
    CHECK(local.shrink <= tuning::kRefineShrink);
  }
  CHECK(rings.size() == tuning::kRefineExtraRings.size());
  CHECK(shrinks.size() == 2);
  CHECK(sweeps.size() == 2);
  CHECK(tried.size() == rings.size() * shrinks.size() * sweeps.size());
  CHECK(tried.size() == std::size_t(tuning::kRefinePasses));
  // The first pass is the plain one, and later passes cycle through the same combinations.
  CHECK(refinementForPass(0).rings == tuning::kRefineRings);
  CHECK(refinementForPass(0).shrink == tuning::kRefineShrink);
  CHECK(refinementForPass(0).sweeps == tuning::kRefineSweeps);
  CHECK(refinementForPass(tuning::kRefinePasses).rings == refinementForPass(0).rings);
}
