// The before | after | error picture of `sdm fit --preview`, through the library.
#include <glm/geometric.hpp>

#include <algorithm>
#include <catch2/catch.hpp>

#include "picture_checks.h"
#include "primitives/primitives.h"
#include "render/colour_map.h"
#include "render/fit_preview_figure.h"
#include "render/renderer.h"

using namespace sdm;
using namespace sdm::test;

TEST_CASE("the fit preview shows before, after and error side by side", "[render][preview]") {
  PrimitiveSpec spec;
  spec.kind = "sphere";
  spec.level = 3;
  spec.radius = 2.0f;
  const Mesh before = makePrimitive(spec);  // a template placed around the target
  spec.kind = "ellipsoid";
  const Mesh after = makePrimitive(spec);   // the "fit": an ellipsoid inside that sphere

  FitPreviewInput input;
  input.before = before.positions;
  input.after = after.positions;
  input.triangles = before.triangles;  // the same connectivity: both are level-3 icospheres
  REQUIRE(before.triangles == after.triangles);
  input.measure = [](std::span<const glm::vec3> points) {
    std::vector<float> distances;
    for (const glm::vec3& p : points) distances.push_back(std::fabs(p.z) * 0.1f);
    return distances;
  };
  input.targetDiagonal = 3.0f;
  input.targetPositions = after.positions;
  input.targetTriangles = after.triangles;
  input.size = 128;
  const Image image = renderFitPreview(*makeRenderer(), input);
  REQUIRE(image.width == 3 * 128);
  REQUIRE(image.height > 128);

  const auto panel = [&](int i) {
    Image p(128, 128, glm::vec3(1.0f));
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x < 128; ++x) p.set(x, y, image.get(i * 128 + x, y));
    return p;
  };
  const auto drawn = [](const Image& p) { return pixelsWhere(p, [](glm::vec3 c) { return !isBackground(c); }); };
  const PixelBox beforeBox = drawn(panel(0)), afterBox = drawn(panel(1)), errorBox = drawn(panel(2));
  // One framing for all three: the template (radius 2) looks bigger than the fit inside it.
  CHECK(beforeBox.count > afterBox.count);
  CHECK(afterBox.count == Approx(errorBox.count).epsilon(0.02));
  // The error panel is in viridis colours, the others are not; nothing is red (no back faces).
  const auto viridisLike = [](glm::vec3 c) {
    for (int i = 0; i <= 64; ++i) {
      // A shaded copy k * v of some viridis colour v (k from the light, 0.7 to 1), give or take
      // what interpolating colours across a face does.
      const glm::vec3 v = viridis(i / 64.0f);
      const float k = glm::dot(c, v) / glm::dot(v, v);
      const glm::vec3 d = glm::abs(c - k * v);
      if (k > 0.65f && k < 1.03f && std::max({d.x, d.y, d.z}) < 0.05f) return true;
    }
    return false;
  };
  // (captions and panel separators are grey)
  const auto coloured = [](glm::vec3 c) { return std::max({c.x, c.y, c.z}) - std::min({c.x, c.y, c.z}) > 0.05f; };
  const int colouredError = pixelsWhere(panel(2), coloured).count;
  CHECK(colouredError > errorBox.count * 8 / 10);
  CHECK(pixelsWhere(panel(2), viridisLike).count > colouredError * 95 / 100);
  CHECK(pixelsWhere(panel(0), viridisLike).count < beforeBox.count / 10);
  for (int i = 0; i < 3; ++i) CHECK(pixelsWhere(panel(i), isRed).count == 0);
}
