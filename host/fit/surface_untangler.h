#pragma once
// sdm's fold-free finish: moves the vertices along the target until every face is positively
// oriented with respect to the target's outward normal, then keeps relaxing toward well-shaped
// faces. This is what the paper lacks (the method notes B.6): its restarts freeze the mesh, so
// folds never unfold.
//
// Each face's map from its reference shape (the template's own triangle, scaled to the target's
// area) to its current shape, seen in the target's tangent plane, has a 2x2 Jacobian J. The
// energy is Garanzha et al.'s untangling energy ("Foldover-free maps in 50 lines of code", 2021):
//   f(J) = ( |J|_F^2 + lambda (det J^2 + 1) ) / chi(det J, eps),  chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2
// which stays finite for inverted faces (so tangled meshes can be optimized at all) and becomes a
// barrier against inversion as eps -> 0. eps follows their continuation rule. The minimization is
// vertex by vertex (2x2 Newton steps in the tangent plane, then projection back onto the target),
// in parallel over colour classes of a vertex colouring, so results do not depend on threads.
#include <span>
#include <vector>

#include <glm/mat2x2.hpp>

#include "core/progress.h"
#include "geometry/mesh_topology.h"
#include "param/reference_shapes.h"
#include "param/vertex_colouring.h"
#include "surface/target_surface.h"

namespace sdm {

struct UntangleOptions {
  int maxSweeps = 300;     // sweeps to untangle
  int relaxSweeps = 30;    // further sweeps once no face is inverted
  double areaWeight = 1.0; // lambda
  int newtonSteps = 2;     // per vertex per sweep
  int sweepsPerEpsilon = 20;  // inner sweeps before eps is updated
};

struct UntangleResult {
  int sweeps = 0;
  std::size_t invertedBefore = 0, invertedAfter = 0;  // faces with det J <= 0
  double minDetAfter = 0.0, epsilon = 0.0, energy = 0.0, seconds = 0.0;
};

UntangleResult untangleOnSurface(const MeshTopology& topology, std::span<const glm::uvec3> triangles,
                                 const TargetSurface& target, const ReferenceShapes& reference,
                                 std::span<const std::uint8_t> fixed, std::vector<glm::vec3>& positions,
                                 std::vector<std::uint32_t>& hints, const UntangleOptions& options, ProgressSink& progress);

}  // namespace sdm
