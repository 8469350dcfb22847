#include "render/fit_preview_figure.h"

#include <cstdio>
#include <vector>

#include "render/figure.h"
#include "render/legend.h"

namespace sdm {

Image renderFitPreview(Renderer& renderer, const FitPreviewInput& input) {
  // The three-quarter view shows front, side and top at once: the one view that best shows a fit.
  const std::vector<View> view = {standardViews(4, input.up).back()};
  std::vector<glm::vec3> everything(input.before.begin(), input.before.end());
  everything.insert(everything.end(), input.after.begin(), input.after.end());
  everything.insert(everything.end(), input.targetPositions.begin(), input.targetPositions.end());
  const Framing framing = frameAll(everything);

  const RenderMesh ghost{input.targetPositions, input.targetTriangles};
  const RenderMesh* ghostOrNull = input.targetTriangles.empty() ? nullptr : &ghost;
  const ErrorColouring error = colourByError(input.after, input.triangles, input.measure);

  std::vector<Panel> panels;
  panels.push_back({std::move(renderer.render({{input.before, input.triangles}, ghostOrNull, framing}, view, input.size).front()), "before"});
  panels.push_back({std::move(renderer.render({{input.after, input.triangles}, ghostOrNull, framing}, view, input.size).front()), "after"});
  // No ghost over the error colours: they must match the colour bar.
  panels.push_back({std::move(renderer.render({error.renderMesh(), nullptr, framing}, view, input.size).front()), "error"});
  const Image legend = colourBarLegend(3 * input.size, textScaleFor(input.size), error.scale,
                                      errorLegendTitle(error.largest, input.targetDiagonal));
  return composeFigure(panels, 3, &legend);
}

}  // namespace sdm
