#pragma once
// Generalized Procrustes alignment: moving shapes of one template (same vertex count, vertex for
// vertex) onto their common mean, so that what is left between them is shape, not pose.
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace sdm {

/// What Procrustes may remove: nothing, a rotation and a translation, or those and a uniform scale.
enum class Alignment { None, Rigid, Similarity };

/// aligned = scale * rotation * p + translation.
struct SimilarityTransform {
  glm::dmat3 rotation{1.0};  // proper rotation (determinant +1)
  double scale = 1.0;
  glm::dvec3 translation{0.0};
  glm::dvec3 apply(const glm::dvec3& p) const { return scale * (rotation * p) + translation; }
};

/// The transform that best maps `from` onto `to` in least squares, vertex for vertex (Kabsch;
/// with Alignment::Similarity also the scale, Umeyama). Alignment::None gives the identity.
SimilarityTransform bestFit(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to,
                            Alignment alignment);

struct ProcrustesResult {
  std::vector<SimilarityTransform> transforms;   // one per input: input -> aligned
  std::vector<std::vector<glm::dvec3>> aligned;  // the inputs, aligned
  std::vector<glm::dvec3> mean;                  // the mean of `aligned`
  int iterations = 0;
  double lastChange = 0.0;  // the mean's last move (RMS, share of its RMS radius)
};

/// Aligns every shape to the current mean and recomputes the mean until it moves less than
/// tuning::kProcrustesTolerance. The mean is kept in the first shape's frame (each new mean is
/// moved rigidly onto the first shape) and, with a scale, at the inputs' mean size (RMS radius
/// about the centroid), so that neither drifts nor shrinks over the iterations.
ProcrustesResult alignShapes(std::span<const std::span<const glm::vec3>> shapes, Alignment alignment);

}  // namespace sdm
