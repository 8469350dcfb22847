#pragma once
// Where the template is too coarse for the target (a face spanning a crease comes out flipped,
// faces at a thin part cross), the fold-free finish asks for smaller faces there: the reference
// triangles shrink around the bad faces, back to their size some rings away, and the vertices
// within those rings relax again on the sphere (lifted_relaxation.h) while the rest stay, so the
// neighbourhood draws in vertices from around it. Every face stays positive on the sphere.
#include <cstdint>
#include <span>
#include <vector>

#include "core/progress.h"
#include "core/tuning.h"
#include "geometry/mesh_topology.h"
#include "param/lifted_relaxation.h"
#include "param/reference_shapes.h"
#include "param/spherical_atlas.h"

namespace sdm {

struct LocalRefinement {
  int rings = tuning::kRefineRings;      // how far from the bad faces vertices move and faces shrink
  double shrink = tuning::kRefineShrink;  // reference area at the bad faces, as a fraction of their own
  int sweeps = tuning::kRefineSweeps;
  double areaWeight = tuning::kRefineAreaWeight;  // times the relaxation's own
};

/// The refinement tried on pass `pass` (from 0) of the finish: the region sizes cycle fastest,
/// then the shrink, then the sweep count, so that twelve passes try every combination once.
LocalRefinement refinementForPass(int pass);

/// `fixed` vertices stay wherever they are. Returns which vertices were free to move.
std::vector<std::uint8_t> refineAround(const SphericalAtlas& atlas, const MeshTopology& topology,
                                       std::span<const glm::uvec3> triangles, ReferenceShapes reference,
                                       std::span<const std::uint32_t> badFaces, std::span<const std::uint8_t> fixed,
                                       const LocalRefinement& refinement, LiftedRelaxOptions relax, LiftedMesh& mesh,
                                       ProgressSink& progress);

}  // namespace sdm
