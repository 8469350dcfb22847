#pragma once
// Building a lifted template for the repair tests: vertices placed on the unit sphere, then lifted
// onto a target through its spherical atlas, with no relaxation in between.
#include <glm/geometric.hpp>

#include <vector>

#include "param/lifted_relaxation.h"
#include "param/spherical_atlas.h"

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

}  // namespace sdm::test
