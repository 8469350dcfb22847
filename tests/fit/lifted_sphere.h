#pragma once
// Building a lifted template for the repair tests: vertices placed on the unit sphere, then lifted
// onto a target through its spherical atlas, with no relaxation in between.
#include <glm/geometric.hpp>

#include <string>
#include <vector>

#include "core/progress.h"
#include "fit/sphere_maps.h"
#include "geometry/mesh_topology.h"
#include "io/mesh_io.h"
#include "param/lifted_relaxation.h"
#include "param/spherical_atlas.h"
#include "primitives/primitives.h"
#include "support/test_support.h"
#include "surface/target_surface.h"

namespace sdm::test {

/// Each position's direction from the origin: the sphere map of a star-shaped mesh centred there
/// (a primitive's icosphere or ellipsoid).
inline std::vector<glm::dvec3> radialSphere(const std::vector<glm::vec3>& positions) {
  std::vector<glm::dvec3> directions;
  directions.reserve(positions.size());
  for (const glm::vec3& p : positions) directions.push_back(glm::normalize(glm::dvec3(p)));
  return directions;
}

/// A template whose vertices sit at `sphere` on the sphere, lifted onto the atlas's target.
inline LiftedMesh liftedOnto(const SphericalAtlas& atlas, std::vector<glm::dvec3> sphere) {
  LiftedMesh mesh;
  mesh.sphere = std::move(sphere);
  mesh.at.reserve(mesh.sphere.size());
  for (const glm::dvec3& y : mesh.sphere) mesh.at.push_back(atlas.locateAnywhere(y));
  liftAll(atlas, mesh);
  return mesh;
}

/// A level-3 icosphere lifted onto a mesh of CGAL's data set through that mesh's sphere map, with
/// no relaxation: far too coarse for thin parts, so its faces come out flipped, crossing and far
/// off the target there.
struct CoarseLift {
  explicit CoarseLift(const std::string& cgalName)
      : target([&] {
          Mesh mesh = readMesh(cgalMesh(cgalName));
          return TargetSurface(std::move(mesh.positions), std::move(mesh.triangles), nullptr, 0, 1);
        }()),
        atlas([&] {
          SilentProgress progress;
          return SphericalAtlas(target.positions(), target.vertexNormals(), target.triangles(), targetSphereMap(target, progress).sphere);
        }()),
        sphere(makePrimitive(parsePrimitiveSpec("sphere:L3"))),
        topology(sphere.positions.size(), sphere.triangles),
        start(liftedOnto(atlas, radialSphere(sphere.positions))) {}

  TargetSurface target;
  SphericalAtlas atlas;
  Mesh sphere;  // the template: its triangles are the lifted mesh's
  MeshTopology topology;
  LiftedMesh start;
};

}  // namespace sdm::test
