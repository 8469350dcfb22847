#pragma once
// Laying out a picture: views in a grid, each named in its corner, a legend strip underneath.
#include <string>
#include <vector>

#include "render/image.h"
#include "render/renderer.h"

namespace sdm {

struct Panel {
  Image image;          // square, all panels the same size
  std::string caption;  // drawn in the top-left corner (where a framed mesh never reaches)
};

/// Columns for `count` panels: one row up to four, then rows of three.
int columnsFor(int count);

/// Panels left to right, top to bottom in `columns` columns, separated by a thin grey line, with
/// `legend` (its width should be the grid's) under them. Size: columns * panel width by
/// rows * panel height (+ legend height).
Image composeFigure(const std::vector<Panel>& panels, int columns, const Image* legend = nullptr);

/// The scene from each of `views`, captioned with the view names and laid out by columnsFor.
Image renderFigure(Renderer& renderer, const RenderScene& scene, const std::vector<View>& views, int size,
                   const Image* legend = nullptr);

}  // namespace sdm
