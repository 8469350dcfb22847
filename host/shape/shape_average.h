#pragma once
// The average of fits of one template, vertex by vertex: Procrustes alignment (procrustes.h),
// the mean, and the principal modes of the aligned inputs around it (shape_modes.h).
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "shape/procrustes.h"
#include "shape/shape_modes.h"

namespace sdm {

struct ShapeAverageOptions {
  Alignment alignment = Alignment::None;
  std::size_t modes = 0;  // at most inputs - 1
};

struct ShapeAverage {
  std::vector<glm::vec3> mean;
  std::vector<SimilarityTransform>
      transforms;  // one per input: input -> aligned (identity without alignment)
  int alignmentIterations = 0;
  double alignmentChange = 0.0;  // the mean's last move, share of its RMS radius
  ShapeModes modes;
};

/// Throws std::invalid_argument for no shapes, shapes of different sizes, or more modes than
/// shapes - 1 (the caller checks these first, naming files and options).
ShapeAverage averageShapes(std::span<const std::span<const glm::vec3>> shapes,
                           const ShapeAverageOptions& options);

}  // namespace sdm
