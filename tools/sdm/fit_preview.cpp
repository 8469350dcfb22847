#include "fit_preview.h"

#include <vector>

#include "eval/quality.h"
#include "render/fit_preview_figure.h"
#include "render/renderer.h"

namespace sdm::cli {

void checkPreviewPath(const std::filesystem::path& png) { requirePngPath(png, "--preview"); }

void writeFitPreview(const PreparedFit& prepared, std::span<const glm::vec3> fittedWelded, const std::filesystem::path& png) {
  FitPreviewInput input;
  input.before = prepared.problem.start;
  input.after = fittedWelded;
  input.triangles = prepared.welded.triangles;
  input.measure = [&](std::span<const glm::vec3> points) { return vertexDistances(points, *prepared.target); };
  input.targetDiagonal = prepared.target->diagonal();
  input.targetPositions = prepared.targetMesh.positions;
  input.targetTriangles = prepared.targetMesh.triangles;
  // The fit lives in the target's frame, or in the template's when a primitive target was placed
  // inside it: z up only when both are sdm primitives (which stand along z), else y as most files.
  input.up = prepared.templateIsPrimitive && prepared.targetIsPrimitive ? UpAxis::Z : UpAxis::Y;
  writePng(renderFitPreview(*makeRenderer(), input), png);
}

}  // namespace sdm::cli
