#include "shape/shape_average.h"

#include <stdexcept>

namespace sdm {

ShapeAverage averageShapes(std::span<const std::span<const glm::vec3>> shapes,
                           const ShapeAverageOptions& options) {
  if (shapes.empty()) throw std::invalid_argument("averageShapes: no shapes");
  for (const auto& shape : shapes)
    if (shape.size() != shapes.front().size())
      throw std::invalid_argument("averageShapes: shapes of different sizes");
  if (options.modes > 0 && options.modes >= shapes.size())
    throw std::invalid_argument("averageShapes: more modes than shapes - 1");

  ProcrustesResult aligned = alignShapes(shapes, options.alignment);
  ShapeAverage average;
  average.mean.assign(aligned.mean.begin(), aligned.mean.end());
  average.transforms = std::move(aligned.transforms);
  average.alignmentIterations = aligned.iterations;
  average.alignmentChange = aligned.lastChange;
  average.modes = principalModes(aligned.aligned, aligned.mean, options.modes);
  return average;
}

}  // namespace sdm
