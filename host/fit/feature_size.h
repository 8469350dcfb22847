#pragma once
// Where the target is thin: the local feature size at each target vertex, half the smaller of its
// thickness (the distance to the opposite side, inward along the normal) and its gap (the
// distance to another part of the surface, outward). A tail, an ear or a leg has a small one, and
// so has a part lying close against another. A face wider than that cuts through the target
// or crosses the faces on the other side, so the fit's feature density (`--density feature`, the
// default of `--method sdm`) puts more vertices there.
#include <vector>

#include "core/tuning.h"
#include "surface/target_surface.h"

namespace sdm {

/// Per target vertex; the diagonal where no ray finds the surface again. Where the target
/// crosses itself, a ray may meet a face from the side a closed surface would not show it (the
/// outward ray a back, the inward ray a front): such a hit is not counted. Parallel,
/// deterministic.
std::vector<float> localFeatureSize(const TargetSurface& target);

struct FeatureDensityOptions {
  double edgeRatio = tuning::kFeatureEdgeRatio;  // wanted edge length, in local feature sizes
  double maxDensity = tuning::kFeatureMaxDensity;  // the most a region may be denser than uniform
};

/// Vertex density per target vertex for a template of `templateFaces` faces: (h / (edgeRatio
/// lfs))^2 clamped to [1, maxDensity], where h is the edge length the template would have spread
/// evenly over the target. Then 3 passes of the larger of a vertex's value and its ring's mean,
/// so that face sizes change gradually. All 1 where the target is nowhere thinner than h.
std::vector<double> featureSizeDensity(const TargetSurface& target, std::size_t templateFaces,
                                       const FeatureDensityOptions& options = {});

/// Where the target crosses itself (an arm pushed into the torso), faces that follow both sheets
/// cross each other; faces larger than the overlap span it instead. So every target vertex within
/// `reach` template edges (h, as above) of a face that meets another away from a shared vertex
/// gets density `sparse`. Returns how many did (0 for a target that crosses nowhere, or a point
/// cloud).
std::size_t sparseAtCrossings(const TargetSurface& target, std::size_t templateFaces, std::vector<double>& density,
                              double reach = tuning::kCrossingSparseReach, double sparse = tuning::kCrossingSparseDensity);

}  // namespace sdm
