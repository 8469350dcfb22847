// The Vulkan renderer against the software one: the same pictures (colours to within rounding,
// edges to within a pixel), every feature under the validation layer, both memory strategies,
// and the choice between the renderers (makeRenderer, `sdm render --renderer`).
#include <glm/geometric.hpp>

#include <catch2/catch.hpp>
#include <iostream>

#include "core/errors.h"
#include "io/mesh_io.h"
#include "picture_checks.h"
#include "primitives/primitives.h"
#include "render/vulkan_renderer.h"
#include "renderers_under_test.h"
#include "support/test_support.h"
#include "support/test_meshes.h"

using namespace sdm;
using namespace sdm::test;

namespace {

Mesh primitive(const std::string& kind, int level = 3) {
  PrimitiveSpec spec;
  spec.kind = kind;
  spec.level = level;
  return makePrimitive(spec);
}

// Colours that vary smoothly over the surface, as the error and labels pictures give.
std::vector<glm::vec3> directionColours(const Mesh& mesh) {
  std::vector<glm::vec3> colours;
  for (const glm::vec3& p : mesh.positions) colours.push_back(0.5f + 0.5f * glm::normalize(p + glm::vec3(1e-6f)));
  return colours;
}

// Every view of `scene` from both renderers, compared picture by picture.
void requireAgreement(const std::string& what, const RenderScene& scene, const std::vector<View>& views, int size) {
  const std::unique_ptr<Renderer> vulkan = rendererUnderTest(RendererChoice::Vulkan);
  const std::vector<Image> fromVulkan = vulkan->render(scene, views, size);
  requireNoValidationMessages(*vulkan);
  const std::vector<Image> fromSoftware = makeSoftwareRenderer()->render(scene, views, size);
  REQUIRE(fromVulkan.size() == views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    const PictureAgreement agreement = compareImages(fromVulkan[v], fromSoftware[v]);
    // Reported, so that the figures in docs/render.md can be checked.
    std::cout << "vulkan vs software, " << what << ", " << views[v].name << ": mean difference " << agreement.meanDifference
              << " levels, " << 100.0 * agreement.fractionWithin << " % of pixels within 3 levels\n";
    INFO(what << ", " << views[v].name);
    CHECK(agreement.meanDifference < 2.0);    // levels of 255, per channel
    CHECK(agreement.fractionWithin > 0.99);  // the rest: pixels along edges
    CHECK(pixelsWhere(fromVulkan[v], [](glm::vec3 c) { return !isBackground(c); }).count > 0);
  }
}

}  // namespace

TEST_CASE("the Vulkan renderer draws the software renderer's pictures", "[render][vulkan]") {
  SECTION("shaded, with a ghost in front and behind") {
    const Mesh mesh = readMesh(assetPath("cow.off"));
    const Mesh ghost = primitive("ellipsoid");
    std::vector<glm::vec3> everything = mesh.positions;
    everything.insert(everything.end(), ghost.positions.begin(), ghost.positions.end());
    const RenderMesh ghostMesh{ghost.positions, ghost.triangles};
    requireAgreement("cow with ghost", {{mesh.positions, mesh.triangles}, &ghostMesh, frameAll(everything)},
                     standardViews(6, UpAxis::Y), 128);
  }
  SECTION("vertex colours, lightly shaded") {
    const Mesh mesh = primitive("humanoid");
    const std::vector<glm::vec3> colours = directionColours(mesh);
    RenderMesh coloured{mesh.positions, mesh.triangles};
    coloured.vertexColours = colours;
    coloured.shading = 0.3f;
    requireAgreement("vertex colours", {coloured, nullptr, frameAll(mesh.positions)}, standardViews(4), 128);
  }
  SECTION("flagged faces red, back faces not") {
    const Mesh mesh = torus(24, 36);
    std::vector<std::uint8_t> flagged(mesh.triangles.size(), 0);
    for (std::size_t f = 0; f < flagged.size(); f += 7) flagged[f] = 1;
    RenderMesh marked{mesh.positions, mesh.triangles};
    marked.redFaces = flagged;
    marked.backFacesRed = false;
    requireAgreement("flagged faces", {marked, nullptr, frameAll(mesh.positions)}, standardViews(4), 128);
  }
  SECTION("an open mesh seen from inside") {
    Mesh mesh = primitive("sphere", 3);
    std::erase_if(mesh.triangles, [&](const glm::uvec3& t) { return mesh.positions[t.x].y < -0.3f; });  // a hole facing the front view
    requireAgreement("open sphere", {{mesh.positions, mesh.triangles}, nullptr, frameAll(mesh.positions)}, standardViews(4), 128);
  }
}

TEST_CASE("the Vulkan renderer draws every feature without a validation message, in either memory strategy",
          "[render][vulkan]") {
  const Mesh mesh = primitive("sphere", 3);
  const Mesh ghost = primitive("capsule");
  const std::vector<glm::vec3> colours = directionColours(mesh);
  std::vector<std::uint8_t> flagged(mesh.triangles.size(), 0);
  for (std::size_t f = 0; f < flagged.size(); f += 5) flagged[f] = 1;
  RenderMesh subject{mesh.positions, mesh.triangles};
  subject.vertexColours = colours;
  subject.redFaces = flagged;
  const RenderMesh ghostMesh{ghost.positions, ghost.triangles};
  const RenderScene scene{subject, &ghostMesh, frameAll(ghost.positions)};
  const std::vector<View> views = standardViews(6);

  std::vector<std::vector<Image>> pictures;
  for (engine::MemoryStrategy memory : {engine::MemoryStrategy::HostVisible, engine::MemoryStrategy::Staging}) {
    engine::DeviceOptions options;
    options.validation = true;
    options.synchronizationValidation = true;
    options.memory = memory;
    VulkanRenderer renderer(options);
    CHECK(renderer.name().rfind("vulkan (", 0) == 0);
    pictures.push_back(renderer.render(scene, views, 64));
    // Another size (the targets are made again), no ghost, and nothing to draw.
    const std::vector<Image> smaller = renderer.render({subject, nullptr, scene.framing}, std::span(views).first(2), 37);
    REQUIRE(smaller.size() == 2);
    CHECK(smaller[1].width == 37);
    CHECK(renderer.render(scene, {}, 64).empty());
    requireNoValidationMessages(renderer);
  }
  REQUIRE(pictures[0].size() == views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    INFO(views[v].name);
    CHECK(pictures[0][v].rgb == pictures[1][v].rgb);
    CHECK(pixelsWhere(pictures[0][v], isRed).count > 0);
  }
}

TEST_CASE("the Vulkan renderer refuses a mesh that does not hold together", "[render][vulkan]") {
  const Mesh mesh = primitive("sphere", 1);
  VulkanRenderer renderer;
  const std::vector<View> views = standardViews(1);
  std::vector<glm::uvec3> broken = mesh.triangles;
  broken.back().z = std::uint32_t(mesh.positions.size());
  CHECK_THROWS_AS(renderer.render({{mesh.positions, broken}, nullptr, Framing{}}, views, 32), std::invalid_argument);
  RenderMesh wrongColours{mesh.positions, mesh.triangles};
  const std::vector<glm::vec3> colours(3, glm::vec3(1.0f));
  wrongColours.vertexColours = colours;
  CHECK_THROWS_AS(renderer.render({wrongColours, nullptr, Framing{}}, views, 32), std::invalid_argument);
  // Non-finite corners are left out, as the software renderer leaves them out.
  std::vector<glm::vec3> positions = mesh.positions;
  positions[0].x = std::numeric_limits<float>::quiet_NaN();
  const RenderScene scene{{positions, mesh.triangles}, nullptr, frameAll(mesh.positions)};
  const PictureAgreement agreement = compareImages(renderer.render(scene, views, 64).at(0), makeSoftwareRenderer()->render(scene, views, 64).at(0));
  CHECK(agreement.fractionWithin > 0.99);
}

TEST_CASE("makeRenderer prefers Vulkan and gives software on request", "[render][vulkan]") {
  CHECK(makeRenderer(RendererChoice::Software)->name() == "software");
  CHECK(makeRenderer(RendererChoice::Vulkan)->name().rfind("vulkan (", 0) == 0);
  CHECK(makeRenderer(RendererChoice::Auto)->name().rfind("vulkan (", 0) == 0);  // lavapipe is there
  CHECK(parseRendererChoice("software") == RendererChoice::Software);
  CHECK(parseRendererChoice("auto") == RendererChoice::Auto);
  CHECK_THROWS_AS(parseRendererChoice("gpu"), InputError);
}

TEST_CASE("sdm render --renderer chooses, and refuses Vulkan without a device", "[render][vulkan][cli]") {
  const auto dir = scratchDir("render-renderer");
  const auto png = dir / "sphere.png";
  const std::string arguments = "render sphere:L2 --views 2 --size 48 -o " + shellQuote(png.string());
  for (const std::string choice : {"software", "vulkan", "auto"}) {
    const CommandResult result = runSdm(arguments + " --renderer " + choice);
    INFO(result.err);
    REQUIRE(result.exitCode == 0);
    CHECK_THAT(result.err, Catch::Contains(choice == "software" ? "software renderer" : "vulkan ("));
  }
  // No Vulkan driver at all: the loader is pointed at a driver file that does not exist.
  const std::string noDriver = "VK_DRIVER_FILES=/nonexistent.json VK_ICD_FILENAMES=/nonexistent.json ";
  {
    const CommandResult result = runCommand(noDriver + shellQuote(SDM_CLI_PATH) + " " + arguments + " --renderer vulkan");
    INFO(result.err);
    CHECK(result.exitCode == 2);
    CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
    CHECK_THAT(result.err, Catch::Contains("Vulkan renderer cannot start"));
  }
  {
    const CommandResult result = runCommand(noDriver + shellQuote(SDM_CLI_PATH) + " " + arguments);
    INFO(result.err);
    CHECK(result.exitCode == 0);
    CHECK_THAT(result.err, Catch::Contains("drawing with the software renderer"));
    CHECK_THAT(result.err, Catch::Contains("software renderer)"));
  }
  {
    const CommandResult result = runSdm(arguments + " --renderer gpu");
    CHECK(result.exitCode == 2);
    CHECK_THAT(result.err, Catch::Contains("--renderer: unknown renderer 'gpu'"));
  }
}
