#pragma once
// A one-to-one map of a closed genus-0 mesh onto the unit sphere, valid by construction (Praun &
// Hoppe, "Spherical parametrization and remeshing", 2003): simplify to a tetrahedron, embed it,
// then undo the collapses one by one, placing each returning vertex inside the region where all
// its faces are positively oriented (it exists: just beside the vertex it had collapsed into) and
// relaxing its neighbourhood with a barrier energy that never lets a face turn over.
//
// The result is the common domain through which sdm makes fits fold-free (fitter.cpp): every
// spherical triangle is positively oriented and the faces cover the sphere exactly once.
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/progress.h"
#include "core/tuning.h"
#include "geometry/mesh_topology.h"
#include "param/reference_shapes.h"

namespace sdm {

struct SphereMapOptions {
  double lambda = tuning::kRelaxLambda;  // area weight of the distortion energy
  std::optional<int> finalSweeps;        // sweeps over the whole mesh at the end; default fullResolutionSweeps
};

/// Sweeps over the whole mesh after its progressive embedding: as many as
/// tuning::kSphereMapSweepMoves vertex moves allow, within kSphereMapMinSweeps..kSphereMapMaxSweeps;
/// they bring the map nearer its energy's minimum.
int fullResolutionSweeps(std::size_t vertices);

struct SphereMap {
  std::vector<glm::dvec3> positions;  // unit vectors, one per vertex
  std::size_t invertedFaces = 0;      // faces with a non-positive orientation (0 unless something failed)
  double seconds = 0.0;
};

/// Embeds the mesh (validated closed genus 0) on the unit sphere.
SphereMap embedOnSphere(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                        const SphereMapOptions& options, ProgressSink& progress);

/// Gauss-Seidel sweeps of the barrier energy on the sphere, colour class by colour class. Faces
/// stay positively oriented; `pull` (optional, one per vertex) draws vertices toward points with
/// weight `pullWeight`; `fixed` vertices do not move.
struct SpherePull {
  std::span<const glm::dvec3> targets;
  double weight = 0.0;
};
void relaxOnSphere(std::vector<glm::dvec3>& sphere, std::span<const glm::uvec3> triangles, const MeshTopology& topology,
                   const ReferenceShapes& reference, double lambda, int sweeps, std::span<const std::uint8_t> fixed,
                   const SpherePull& pull = {});

/// Number of faces whose spherical orientation det[a, b, c] is not positive.
std::size_t countInvertedOnSphere(std::span<const glm::dvec3> sphere, std::span<const glm::uvec3> triangles);

}  // namespace sdm
