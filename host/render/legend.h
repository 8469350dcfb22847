#pragma once
// Legends drawn as a strip under a figure, so that they never cover the mesh: a colour bar with
// its scale for error pictures, colour swatches with names for label pictures.
#include <string>
#include <vector>

#include "render/image.h"

namespace sdm {

/// Pixels per font pixel that suit a picture whose views are `viewSize` pixels wide.
int textScaleFor(int viewSize);

/// A `width`-wide strip: `title` on the left, and a horizontal viridis bar from 0 to `maxValue`
/// in the bottom-right corner with tick numbers under it (three significant digits).
Image colourBarLegend(int width, int scale, float maxValue, const std::string& title);

struct Swatch {
  glm::vec3 colour;
  std::string label;
};

/// A `width`-wide strip: `title`, then a coloured square and its label for each swatch.
Image swatchLegend(int width, int scale, const std::vector<Swatch>& swatches, const std::string& title);

/// "DISTANCE TO TARGET, MAX 0.0123 (1.23% OF THE DIAGONAL)": the title of an error colour bar.
std::string errorLegendTitle(float maxDistance, float targetDiagonal);
/// "distance to the nearest data, max 0.012 (0.8% of the diagonal)"; no percentage when the
/// diagonal is 0 (unknown).
std::string supportLegendTitle(float maxDistance, float dataDiagonal);

/// The number as a colour bar shows it: three significant digits, no exponent for ordinary sizes.
std::string scaleNumber(double value);

}  // namespace sdm
