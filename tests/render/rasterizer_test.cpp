// Scenes whose pictures can be predicted without the renderer: the silhouette of a sphere, a cube
// seen face-on, a flat grid with a block of reversed faces. Each is drawn by the software and by
// the Vulkan renderer (validated), which must both come out as predicted.
#include <glm/geometric.hpp>

#include <catch2/catch.hpp>
#include <cmath>

#include "picture_checks.h"
#include "primitives/primitives.h"
#include "render/palette.h"
#include "render/rasterizer.h"
#include "render/renderer.h"
#include "renderers_under_test.h"

using namespace sdm;
using namespace sdm::test;

namespace {

// The camera of rasterizer.cpp: the framing ball's radius spans 0.95 of half the view.
double pixelsPerUnit(const Framing& framing, int size) { return 0.95 * 0.5 * size / framing.radius; }

View frontView() { return standardViews(1).front(); }  // looks along +y, z up, x to the right

Image draw(Renderer& renderer, const RenderMesh& mesh, const View& view, const Framing& framing, int size,
           const RenderMesh* ghost = nullptr) {
  const std::vector<View> views = {view};
  Image image = renderer.render({mesh, ghost, framing}, views, size).at(0);
  requireNoValidationMessages(renderer);
  return image;
}

// A flat n x n grid of square cells in the plane y = 0 covering x, z in [-1, 1], facing the front
// camera (normal -y). Cells with column in [c0, c1] and row in [r0, r1] are wound the other way.
Mesh gridWithReversedBlock(int n, int c0, int c1, int r0, int r1) {
  Mesh mesh;
  for (int row = 0; row <= n; ++row)
    for (int column = 0; column <= n; ++column)
      mesh.positions.push_back({-1.0f + 2.0f * column / n, 0.0f, -1.0f + 2.0f * row / n});
  const auto at = [n](int column, int row) { return std::uint32_t(row * (n + 1) + column); };
  for (int row = 0; row < n; ++row)
    for (int column = 0; column < n; ++column) {
      const std::uint32_t a = at(column, row), b = at(column + 1, row), c = at(column + 1, row + 1), d = at(column, row + 1);
      // (b - a) x (d - a) = x cross z = -y: toward the camera.
      glm::uvec3 t0(a, b, d), t1(b, c, d);
      if (column >= c0 && column <= c1 && row >= r0 && row <= r1) std::swap(t0.y, t0.z), std::swap(t1.y, t1.z);
      mesh.triangles.push_back(t0), mesh.triangles.push_back(t1);
    }
  return mesh;
}

}  // namespace

TEST_CASE("a sphere's silhouette covers pi r^2 pixels", "[render]") {
  const RendererChoice choice = GENERATE(RendererChoice::Software, RendererChoice::Vulkan);
  const std::unique_ptr<Renderer> renderer = rendererUnderTest(choice);
  INFO(renderer->name());
  PrimitiveSpec spec;
  spec.kind = "sphere";
  spec.level = 5;
  const Mesh sphere = makePrimitive(spec);
  const Framing framing{glm::vec3(0.0f), 1.25f};
  const int size = 256;
  const double r = pixelsPerUnit(framing, size);  // the unit sphere's radius in pixels
  for (const View& view : standardViews(6)) {
    INFO(view.name);
    const Image image = draw(*renderer, {sphere.positions, sphere.triangles}, view, framing, size);
    const PixelBox drawn = pixelsWhere(image, [](glm::vec3 c) { return !isBackground(c); });
    CHECK(drawn.count == Approx(M_PI * r * r).epsilon(0.01));
    // Centred: the box spans the diameter around the middle of the view.
    CHECK(std::abs(0.5 * (drawn.x0 + drawn.x1 + 1) - 0.5 * size) <= 1.0);
    CHECK(std::abs(0.5 * (drawn.y0 + drawn.y1 + 1) - 0.5 * size) <= 1.0);
    CHECK(drawn.x1 - drawn.x0 + 1 == Approx(2.0 * r).margin(2.0));
    CHECK(pixelsWhere(image, isRed).count == 0);  // a closed outward mesh shows no back face
  }
}

TEST_CASE("a cube seen face-on is a square of known size and one shade", "[render]") {
  const RendererChoice choice = GENERATE(RendererChoice::Software, RendererChoice::Vulkan);
  const std::unique_ptr<Renderer> renderer = rendererUnderTest(choice);
  INFO(renderer->name());
  PrimitiveSpec spec;
  spec.kind = "box";
  spec.resolution = 4;
  const Mesh cube = makePrimitive(spec);  // unit edges, centred at the origin
  const Framing framing{glm::vec3(0.0f), 1.1f};  // edges fall between pixel centres
  const int size = 200;
  const View view = frontView();
  const Image image = draw(*renderer, {cube.positions, cube.triangles}, view, framing, size);
  const double side = pixelsPerUnit(framing, size);  // 86.4 pixels
  const PixelBox drawn = pixelsWhere(image, [](glm::vec3 c) { return !isBackground(c); });
  CHECK(drawn.x1 - drawn.x0 + 1 == Approx(side).margin(1.0));
  CHECK(drawn.y1 - drawn.y0 + 1 == Approx(side).margin(1.0));
  CHECK(drawn.count == Approx(side * side).margin(2.0 * side));

  // The face's normal is -y, the view's; its shade follows from the light of rasterizer.cpp
  // (toward the camera, a little up and right): grey * (0.35 + 0.65 |n . light|).
  const glm::vec3 forward = glm::normalize(view.direction);
  const glm::vec3 right = glm::normalize(glm::cross(forward, view.up));
  const glm::vec3 up = glm::cross(right, forward);
  const glm::vec3 light = glm::normalize(-forward + 0.5f * up + 0.3f * right);
  const float expected = palette::kGrey.x * (0.35f + 0.65f * std::fabs(glm::dot(glm::vec3(0, -1, 0), light)));
  const PixelBox uniform = pixelsWhere(image, [&](glm::vec3 c) {
    return std::fabs(c.x - expected) <= 1.0f / 255 && std::fabs(c.y - expected) <= 1.0f / 255 &&
           std::fabs(c.z - expected) <= 1.0f / 255;
  });
  CHECK(uniform.count == drawn.count);
}

TEST_CASE("reversed faces are red exactly where they are", "[render]") {
  const RendererChoice choice = GENERATE(RendererChoice::Software, RendererChoice::Vulkan);
  const std::unique_ptr<Renderer> renderer = rendererUnderTest(choice);
  INFO(renderer->name());
  const int n = 10;
  const int c0 = 2, c1 = 4, r0 = 5, r1 = 7;  // x in [-0.6, 0], z in [0, 0.6]
  const Mesh grid = gridWithReversedBlock(n, c0, c1, r0, r1);
  const Framing framing{glm::vec3(0.0f), 1.25f};
  const int size = 200;
  const Image image = draw(*renderer, {grid.positions, grid.triangles}, frontView(), framing, size);

  // Pixel centres inside the block's screen rectangle: x = 100 + 76 x_world, y = 100 - 76 z_world.
  const double s = pixelsPerUnit(framing, size), half = 0.5 * size;
  const double left = half + s * (-1.0 + 2.0 * c0 / n), right = half + s * (-1.0 + 2.0 * (c1 + 1) / n);
  const double top = half - s * (-1.0 + 2.0 * (r1 + 1) / n), bottom = half - s * (-1.0 + 2.0 * r0 / n);
  const int x0 = int(std::ceil(left - 0.5)), x1 = int(std::floor(right - 0.5));
  const int y0 = int(std::ceil(top - 0.5)), y1 = int(std::floor(bottom - 0.5));
  const PixelBox red = pixelsWhere(image, isRed);
  CHECK(red.x0 == x0);
  CHECK(red.x1 == x1);
  CHECK(red.y0 == y0);
  CHECK(red.y1 == y1);
  CHECK(red.count == (x1 - x0 + 1) * (y1 - y0 + 1));  // all of the block, nothing else

  SECTION("and only there when marked as flipped instead of seen from behind") {
    std::vector<std::uint8_t> flipped(grid.triangles.size(), 0);
    for (std::size_t f = 0; f < grid.triangles.size(); ++f) {
      const int cell = int(f / 2), column = cell % n, row = cell / n;
      flipped[f] = column >= c0 && column <= c1 && row >= r0 && row <= r1;
    }
    RenderMesh marked{grid.positions, grid.triangles};
    marked.redFaces = flipped;
    marked.backFacesRed = false;
    // Seen from behind, the same block is red and the rest is not.
    const View back = standardViews(5).back();
    const Image fromBehind = draw(*renderer, marked, back, framing, size);
    const PixelBox redBehind = pixelsWhere(fromBehind, isRed);
    CHECK(redBehind.count == Approx(red.count).margin(2 * (x1 - x0 + y1 - y0 + 2)));
    CHECK(pixelsWhere(fromBehind, [](glm::vec3 c) { return !isBackground(c); }).count > 4 * redBehind.count);
  }
}

TEST_CASE("pictures are never blank, whichever view and up axis", "[render]") {
  const RendererChoice choice = GENERATE(RendererChoice::Software, RendererChoice::Vulkan);
  const std::unique_ptr<Renderer> renderer = rendererUnderTest(choice);
  INFO(renderer->name());
  PrimitiveSpec spec;
  spec.kind = "humanoid";
  spec.resolution = 24;
  const Mesh humanoid = makePrimitive(spec);
  const Framing framing = frameAll(humanoid.positions);
  for (UpAxis up : {UpAxis::X, UpAxis::Y, UpAxis::Z})
    for (const View& view : standardViews(6, up)) {
      INFO(view.name << " up " << int(up));
      const Image image = draw(*renderer, {humanoid.positions, humanoid.triangles}, view, framing, 96);
      const PixelBox drawn = pixelsWhere(image, [](glm::vec3 c) { return !isBackground(c); });
      CHECK(drawn.count > 96 * 96 / 50);
      // Framed: nothing touches the border.
      CHECK(drawn.x0 > 0);
      CHECK(drawn.y0 > 0);
      CHECK(drawn.x1 < 95);
      CHECK(drawn.y1 < 95);
    }
  CHECK(standardViews(99).size() == 6);
  CHECK(standardViews(0).size() == 1);
}

TEST_CASE("the z-up front view stands a humanoid upright", "[render]") {
  const RendererChoice choice = GENERATE(RendererChoice::Software, RendererChoice::Vulkan);
  const std::unique_ptr<Renderer> renderer = rendererUnderTest(choice);
  INFO(renderer->name());
  PrimitiveSpec spec;
  spec.kind = "humanoid";
  spec.resolution = 24;
  const Mesh humanoid = makePrimitive(spec);  // 2 tall along z, 1.6 wide along x, 0.48 deep
  const Image image = draw(*renderer, {humanoid.positions, humanoid.triangles}, frontView(), frameAll(humanoid.positions), 128);
  const PixelBox drawn = pixelsWhere(image, [](glm::vec3 c) { return !isBackground(c); });
  CHECK(drawn.y1 - drawn.y0 > drawn.x1 - drawn.x0);  // taller than wide
}

TEST_CASE("a ghost lying on the mesh leaves it untouched and tints only what sticks out", "[render]") {
  const RendererChoice choice = GENERATE(RendererChoice::Software, RendererChoice::Vulkan);
  const std::unique_ptr<Renderer> renderer = rendererUnderTest(choice);
  INFO(renderer->name());
  PrimitiveSpec spec;
  spec.kind = "sphere";
  spec.level = 3;
  const Mesh sphere = makePrimitive(spec);
  spec.radius = 1.2f;
  const Mesh bigger = makePrimitive(spec);
  const RenderMesh mesh{sphere.positions, sphere.triangles};
  const Framing framing{glm::vec3(0.0f), 1.3f};
  const View view = frontView();
  const Image plain = draw(*renderer, mesh, view, framing, 128);
  const RenderMesh same{sphere.positions, sphere.triangles};
  CHECK(draw(*renderer, mesh, view, framing, 128, &same).rgb == plain.rgb);

  const RenderMesh around{bigger.positions, bigger.triangles};
  const Image ghosted = draw(*renderer, mesh, view, framing, 128, &around);
  int tintedBackground = 0, changedMesh = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      if (isBackground(plain.get(x, y))) tintedBackground += !isBackground(ghosted.get(x, y));
      else changedMesh += ghosted.get(x, y) != plain.get(x, y);
    }
  CHECK(tintedBackground > 0);  // the ring of the bigger ghost around the sphere
  CHECK(changedMesh > 0);       // and the ghost in front of the sphere, faintly
  CHECK(pixelsWhere(ghosted, isRed).count == 0);
}

TEST_CASE("the software renderer draws what renderView draws", "[render]") {
  PrimitiveSpec spec;
  spec.kind = "capsule";
  spec.height = 3.0f;
  const Mesh capsule = makePrimitive(spec);
  const RenderScene scene{{capsule.positions, capsule.triangles}, nullptr, frameAll(capsule.positions)};
  const std::vector<View> views = standardViews(4);
  REQUIRE(makeRenderer());
  std::unique_ptr<Renderer> renderer = makeSoftwareRenderer();
  const std::vector<Image> images = renderer->render(scene, views, 64);
  REQUIRE(images.size() == views.size());
  for (std::size_t i = 0; i < views.size(); ++i) CHECK(images[i].rgb == renderView(scene.mesh, views[i], scene.framing, 64).rgb);
  CHECK(renderer->name() == "software");
}
