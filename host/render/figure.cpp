#include "render/figure.h"

#include <algorithm>

#include "render/bitmap_font.h"
#include "render/legend.h"
#include "render/palette.h"

namespace sdm {
namespace {

const glm::vec3 kSeparator(0.85f);
const glm::vec3 kCaption(0.45f);

}  // namespace

int columnsFor(int count) { return count <= 4 ? std::max(count, 1) : 3; }

Image composeFigure(const std::vector<Panel>& panels, int columns, const Image* legend) {
  if (panels.empty()) return {};
  columns = std::clamp(columns, 1, int(panels.size()));
  const int rows = (int(panels.size()) + columns - 1) / columns;
  const int w = panels.front().image.width, h = panels.front().image.height;
  const int legendHeight = legend ? legend->height : 0;
  Image figure(columns * w, rows * h + legendHeight, palette::kBackground);
  const int scale = textScaleFor(w);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int x = int(i) % columns * w, y = int(i) / columns * h;
    figure.paste(panels[i].image, x, y);
    drawText(figure, x + 4 * scale, y + 4 * scale, panels[i].caption, scale, kCaption);
    // Separators on the panels' shared edges, so the figure's size stays a multiple of the panel.
    if (x > 0) figure.fill(x, y, 1, h, kSeparator);
    if (y > 0) figure.fill(x, y, w, 1, kSeparator);
  }
  if (legend) {
    figure.paste(*legend, 0, rows * h);
    figure.fill(0, rows * h, figure.width, 1, kSeparator);
  }
  return figure;
}

Image renderFigure(Renderer& renderer, const RenderScene& scene, const std::vector<View>& views, int size,
                   const Image* legend) {
  std::vector<Image> images = renderer.render(scene, views, size);
  std::vector<Panel> panels;
  for (std::size_t i = 0; i < images.size(); ++i) panels.push_back({std::move(images[i]), views[i].name});
  return composeFigure(panels, columnsFor(int(panels.size())), legend);
}

}  // namespace sdm
