#include "render/legend.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "render/bitmap_font.h"
#include "render/colour_map.h"
#include "render/palette.h"

namespace sdm {
namespace {

// Layout in font pixels (times `scale`): padding, a text line, the bar and its ticks.
constexpr int kPad = 4, kLine = kGlyphHeight, kBar = 10, kTick = 2, kGap = 2;

}  // namespace

int textScaleFor(int viewSize) { return std::max(1, viewSize / 256); }

std::string scaleNumber(double value) {
  if (value == 0.0) return "0";
  char text[32];
  const double magnitude = std::fabs(value);
  if (magnitude >= 100.0 && magnitude < 1e5) std::snprintf(text, sizeof text, "%.0f", value);
  else if (magnitude >= 1e-3 && magnitude < 100.0) std::snprintf(text, sizeof text, "%.3g", value);
  else std::snprintf(text, sizeof text, "%.2E", value);
  return text;
}

std::string errorLegendTitle(float maxDistance, float targetDiagonal) {
  std::string title = "distance to target, max " + scaleNumber(maxDistance);
  if (targetDiagonal > 0.0f) title += " (" + scaleNumber(100.0 * maxDistance / targetDiagonal) + "% of the diagonal)";
  return title;
}

std::string supportLegendTitle(float maxDistance, float dataDiagonal) {
  std::string title = "distance to the nearest data, max " + scaleNumber(maxDistance);
  if (dataDiagonal > 0.0f) title += " (" + scaleNumber(100.0 * maxDistance / dataDiagonal) + "% of the diagonal)";
  return title;
}

Image colourBarLegend(int width, int scale, float maxValue, const std::string& title) {
  const int u = scale;
  const int height = (kPad + kLine + kGap + kBar + kTick + kGap + kLine + kPad) * u;
  Image strip(width, height, palette::kBackground);
  drawText(strip, kPad * u, kPad * u, title, u, palette::kText);

  // The bar takes the right part of the strip, at most 128 font pixels long.
  const int barWidth = std::max(16, std::min(width - 2 * kPad * u, 128 * u));
  const int barLeft = width - kPad * u - barWidth;
  const int barTop = (kPad + kLine + kGap) * u;
  for (int x = 0; x < barWidth; ++x)
    strip.fill(barLeft + x, barTop, 1, kBar * u, viridis(float(x) / float(std::max(barWidth - 1, 1))));

  // As many evenly spaced ticks (5, 3 or 2) as leave room between their numbers. Numbers are
  // centred on their ticks but kept inside the strip, so the end ones shift inward.
  for (int ticks : {5, 3, 2}) {
    std::vector<std::string> labels;
    std::vector<int> at, left;
    bool fits = true;
    for (int i = 0; i < ticks; ++i) {
      labels.push_back(scaleNumber(maxValue * i / (ticks - 1.0)));
      at.push_back(barLeft + (barWidth - 1) * i / (ticks - 1));
      const int w = textWidth(labels.back(), u);
      left.push_back(std::clamp(at.back() - w / 2, 0, std::max(width - w, 0)));
      if (i > 0 && left[i] < left[i - 1] + textWidth(labels[i - 1], u) + 3 * u) fits = false;
    }
    if (!fits && ticks > 2) continue;
    for (int i = 0; i < ticks; ++i) {
      strip.fill(at[i], barTop + kBar * u, std::max(u, 1), kTick * u, palette::kText);
      drawText(strip, left[i], barTop + (kBar + kTick + kGap) * u, labels[i], u, palette::kText);
    }
    break;
  }
  return strip;
}

Image swatchLegend(int width, int scale, const std::vector<Swatch>& swatches, const std::string& title) {
  const int u = scale;
  const int height = (kPad + kLine + kGap + kLine + kPad) * u;
  Image strip(width, height, palette::kBackground);
  drawText(strip, kPad * u, kPad * u, title, u, palette::kText);
  int x = kPad * u;
  const int y = (kPad + kLine + kGap) * u;
  for (const Swatch& s : swatches) {
    strip.fill(x, y, kLine * u, kLine * u, s.colour);
    x += (kLine + 3) * u;
    drawText(strip, x, y, s.label, u, palette::kText);
    x += textWidth(s.label, u) + 10 * u;
  }
  return strip;
}

}  // namespace sdm
