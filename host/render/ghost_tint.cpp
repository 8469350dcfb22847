#include "render/ghost_tint.h"

#include <cmath>

#include "render/palette.h"

namespace sdm {

void tintGhost(Image& image, std::span<const float> meshDepth, std::span<const float> ghostDepth, float coincident) {
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::size_t i = std::size_t(y) * image.width + x;
      if (!std::isfinite(ghostDepth[i])) continue;  // the ghost does not cover this pixel
      float opacity = 0.0f;
      if (!std::isfinite(meshDepth[i])) opacity = 0.25f;
      else if (ghostDepth[i] < meshDepth[i] - coincident) opacity = 0.3f;
      else if (ghostDepth[i] > meshDepth[i] + coincident) opacity = 0.12f;
      if (opacity > 0.0f) image.set(x, y, (1.0f - opacity) * image.get(x, y) + opacity * palette::kGhost);
    }
}

}  // namespace sdm
