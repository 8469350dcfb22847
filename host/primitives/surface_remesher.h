#pragma once
// Cleanup of a polygonized implicit surface: isotropic remeshing (Botsch & Kobbelt 2004) with every
// moved vertex projected back onto the implicit surface.
//
// Marching tetrahedra leaves slivers and tiny edges wherever the surface passes close to a grid
// point. Each round here splits long edges, collapses short ones, flips edges towards valence 6
// and relaxes vertices tangentially; a final pass removes the remaining bad triangles (flipping
// the longest edge of an obtuse one, collapsing the shortest edge of a needle). Every operation
// keeps the mesh a closed manifold of the same genus: collapses check the link condition, flips
// refuse to create an existing edge, and nothing is accepted that turns a face away from the
// surface normal.
#include "primitives/implicit_shapes.h"
#include "primitives/marching_tetrahedra.h"

namespace sdm {

struct RemeshOptions {
  double targetEdgeLength = 1.0;
  int rounds = 5;
  double sliverAngleDegrees = 25.0;  // the final pass works on triangles below this angle
};

struct SurfaceSample {
  glm::dvec3 point;
  glm::dvec3 normal;  // unit gradient there
};

/// Moves p onto the zero set of f by Newton steps along the gradient, each step at most maxStep.
SurfaceSample projectOntoSurface(const ImplicitFunction& f, glm::dvec3 p, double maxStep);

/// Remeshes a closed manifold mesh whose vertices lie on or near the zero set of f.
void remeshOntoImplicit(PolygonMesh& mesh, const ImplicitFunction& f, const RemeshOptions& options);

}  // namespace sdm
