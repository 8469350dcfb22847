#pragma once
// The two sphere maps the fold-free finish works through (docs/fitting.md, step 1), and the turn
// that lays the template's map over the learned correspondences.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/progress.h"
#include "surface/target_surface.h"

namespace sdm {

/// A surface's one-to-one map onto the unit sphere: radial projection when that is one-to-one
/// (star-shaped about its area centroid) and spreads area nearly evenly (tuning::kRadialAreaSpread),
/// else the progressive embedding with area weight `lambda`.
struct TemplateSphereMap {
  std::vector<glm::dvec3> sphere;  // per vertex
  bool radial = false;
  double lambda = 0.0;
  double seconds = 0.0;
};

/// The target's map. It depends on the target only, so the fitter computes it while the learning
/// runs.
struct TargetSphereMap {
  std::vector<glm::dvec3> sphere;  // per target vertex
  bool radial = false;
  double seconds = 0.0;
};
TargetSphereMap targetSphereMap(const TargetSurface& target, ProgressSink& progress);

/// The template's map, with the relaxation's own area weight `lambda`: an area-preserving map of a
/// thin template part (a tail) must stretch the faces where it joins the body by a hundred times,
/// which no local relaxation undoes, whereas the fit has no need to keep that part's area.
TemplateSphereMap templateSphereMap(std::span<const glm::vec3> rest, std::span<const glm::uvec3> triangles, double lambda,
                            ProgressSink& progress);

/// `turn` tilted by tuning::kRetryTiltDegrees about an axis drawn from (seed, attempt): another
/// start for a retry, still close to the learned correspondences.
glm::dmat3 tilted(const glm::dmat3& turn, std::uint64_t seed, int attempt);

}  // namespace sdm
