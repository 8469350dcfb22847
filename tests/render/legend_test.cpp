// The colour map, the bitmap font and the legends: what the numbers in a picture say.
#include <catch2/catch.hpp>
#include <cmath>

#include "picture_checks.h"
#include "render/bitmap_font.h"
#include "render/colour_map.h"
#include "render/figure.h"
#include "render/legend.h"
#include "render/palette.h"

using namespace sdm;
using namespace sdm::test;

namespace {

// Relative luminance of sRGB-encoded colours (good enough to order them).
float luminance(glm::vec3 c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

bool near(glm::vec3 a, glm::vec3 b, float tolerance) {
  return std::fabs(a.x - b.x) <= tolerance && std::fabs(a.y - b.y) <= tolerance && std::fabs(a.z - b.z) <= tolerance;
}

}  // namespace

TEST_CASE("viridis runs from dark violet to yellow, lightness always rising", "[render][colour]") {
  CHECK(near(viridis(0.0f), {0.267004f, 0.004874f, 0.329415f}, 1e-6f));
  CHECK(near(viridis(1.0f), {0.993248f, 0.906157f, 0.143936f}, 1e-6f));
  CHECK(near(viridis(0.5f), {0.127568f, 0.566949f, 0.550556f}, 2.0f / 255));  // matplotlib's entry 128
  CHECK(near(viridis(-3.0f), viridis(0.0f), 0.0f));
  CHECK(near(viridis(7.0f), viridis(1.0f), 0.0f));
  CHECK(near(viridis(std::nanf("")), viridis(0.0f), 0.0f));
  for (int i = 1; i <= 100; ++i) CHECK(luminance(viridis(i / 100.0f)) > luminance(viridis((i - 1) / 100.0f)));
}

TEST_CASE("error colours use the scale; labels split at the anchor distance", "[render][colour]") {
  const std::vector<float> distances = {0.0f, 0.5f, 1.0f, 4.0f};
  const std::vector<glm::vec3> colours = errorColours(distances, 1.0f);
  CHECK(near(colours[0], viridis(0.0f), 0.0f));
  CHECK(near(colours[1], viridis(0.5f), 0.0f));
  CHECK(near(colours[3], viridis(1.0f), 0.0f));  // beyond the scale: the top colour
  CHECK(defaultErrorScale(distances) == 4.0f);
  CHECK(defaultErrorScale(std::vector<float>{0.0f, 0.0f}) == 1.0f);  // a perfect fit still has a scale

  std::size_t anchors = 0;
  const std::vector<glm::vec3> labels = labelColours(distances, 0.5f, &anchors);
  CHECK(anchors == 2);
  CHECK(near(labels[0], palette::kAnchor, 0.0f));
  CHECK(near(labels[1], palette::kAnchor, 0.0f));
  CHECK(near(labels[2], palette::kFree, 0.0f));
}

TEST_CASE("the bitmap font draws within its advertised box", "[render][font]") {
  Image image(200, 40, palette::kBackground);
  const std::string text = "Max 0.0123 (1.2%)";
  drawText(image, 3, 5, text, 2, palette::kText);
  const PixelBox ink = pixelsWhere(image, [](glm::vec3 c) { return !isBackground(c); });
  CHECK(ink.count > 0);
  CHECK(ink.x0 >= 3);
  CHECK(ink.y0 >= 5);
  CHECK(ink.x1 < 3 + textWidth(text, 2));
  CHECK(ink.y1 < 5 + kGlyphHeight * 2);
  CHECK(textWidth("", 3) == 0);
  CHECK(textWidth("ab", 1) == 11);
  // Lower case is drawn as upper case; unknown characters as a visible '?'.
  Image lower(40, 10, palette::kBackground), upper(40, 10, palette::kBackground), unknown(40, 10, palette::kBackground);
  drawText(lower, 0, 0, "abc", 1, palette::kText);
  drawText(upper, 0, 0, "ABC", 1, palette::kText);
  drawText(unknown, 0, 0, "@", 1, palette::kText);
  CHECK(lower.rgb == upper.rgb);
  CHECK(pixelsWhere(unknown, [](glm::vec3 c) { return !isBackground(c); }).count > 0);
  // Text off the edges is cut, not a crash.
  drawText(image, -20, 35, "CUT", 3, palette::kText);
}

TEST_CASE("scale numbers have three significant digits", "[render][legend]") {
  CHECK(scaleNumber(0.0) == "0");
  CHECK(scaleNumber(0.0123456) == "0.0123");
  CHECK(scaleNumber(2.5) == "2.5");
  CHECK(scaleNumber(1234.0) == "1234");
  CHECK(scaleNumber(123.4) == "123");
  CHECK(scaleNumber(0.00001234) == "1.23E-05");
  CHECK(errorLegendTitle(0.5f, 10.0f) == "distance to target, max 0.5 (5% of the diagonal)");
}

TEST_CASE("the colour bar runs through viridis, left to right", "[render][legend]") {
  const Image legend = colourBarLegend(400, 1, 0.02f, "distance");
  REQUIRE(legend.width == 400);
  REQUIRE(legend.height > 20);
  // Find the bar: the row with the most viridis-like (non-grey, non-white) pixels.
  int barRow = -1, best = 0;
  for (int y = 0; y < legend.height; ++y) {
    int coloured = 0;
    for (int x = 0; x < legend.width; ++x) {
      const glm::vec3 c = legend.get(x, y);
      coloured += std::fabs(c.x - c.y) > 0.05f || std::fabs(c.y - c.z) > 0.05f;
    }
    if (coloured > best) best = coloured, barRow = y;
  }
  REQUIRE(barRow >= 0);
  int first = -1, last = -1;
  for (int x = 0; x < legend.width; ++x)
    if (!isBackground(legend.get(x, barRow)) && (std::fabs(legend.get(x, barRow).x - legend.get(x, barRow).y) > 0.05f)) {
      if (first < 0) first = x;
      last = x;
    }
  REQUIRE(last > first + 50);
  CHECK(near(legend.get(first, barRow), viridis(0.0f), 2.0f / 255));
  CHECK(near(legend.get(last, barRow), viridis(1.0f), 2.0f / 255));
  // The bar sits in the right-hand corner.
  CHECK(last >= legend.width - 8);
}

TEST_CASE("figures lay panels out in a grid with the legend underneath", "[render][figure]") {
  std::vector<Panel> panels;
  for (int i = 0; i < 5; ++i) panels.push_back({Image(50, 50, glm::vec3(0.1f * i)), "p"});
  CHECK(columnsFor(1) == 1);
  CHECK(columnsFor(4) == 4);
  CHECK(columnsFor(5) == 3);
  CHECK(columnsFor(6) == 3);
  const Image legend(150, 20, palette::kBackground);
  const Image figure = composeFigure(panels, 3, &legend);
  CHECK(figure.width == 150);
  CHECK(figure.height == 2 * 50 + 20);
  CHECK(near(figure.get(25, 40), glm::vec3(0.0f), 1.0f / 255));   // panel 0
  CHECK(near(figure.get(125, 25), glm::vec3(0.2f), 1.0f / 255));  // panel 2, end of the first row
  CHECK(near(figure.get(75, 75), glm::vec3(0.4f), 1.0f / 255));   // panel 4, second row
  CHECK(isBackground(figure.get(125, 75)));                       // no sixth panel
  CHECK(isBackground(figure.get(75, 110)));                       // the legend
}
