// sdm render MESH [--target T] -o OUT.png [--views N] [--size PX] [--color shaded|error|labels|flips]:
// pictures of a mesh (usually a fit) from standard views, coloured to show what is wrong with it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "option_ranges.h"
#include "output_checks.h"
#include "core/errors.h"
#include "eval/quality.h"
#include "io/atomic_file.h"
#include "io/mesh_io.h"
#include "mesh/mesh_report.h"
#include "mesh/weld.h"
#include "pipeline/fit_job.h"
#include "primitives/primitives.h"
#include "render/colour_map.h"
#include "render/error_colouring.h"
#include "render/figure.h"
#include "render/legend.h"
#include "render/palette.h"
#include "render/renderer.h"
#include "surface/data_support.h"
#include "surface/face_orientation.h"
#include "surface/target_surface.h"

namespace sdm::cli {
namespace {

// What counts as an anchor in the labels picture: a vertex this close to the target, as a
// fraction of the target's diagonal (the fitter's anchors sit on the surface; 0.2 % leaves room
// for a mesh written with float text).
constexpr float kAnchorFraction = 0.002f;

enum class Colouring { Shaded, Error, Labels, Flips, Support };

struct RenderOptions {
  std::string mesh, target, output, color = "shaded", up = "auto";
  std::string renderer;  // auto, vulkan, software; empty: SDM_RENDERER, else auto
  int views = 4, size = 512;
  float errorMax = 0.0f;
};

Colouring parseColouring(const std::string& text) {
  if (text == "shaded") return Colouring::Shaded;
  if (text == "error") return Colouring::Error;
  if (text == "labels") return Colouring::Labels;
  if (text == "flips") return Colouring::Flips;
  if (text == "support") return Colouring::Support;
  throw InputError("--color: unknown colouring '" + text + "' (shaded, error, labels, flips or support)");
}

bool isPrimitiveInput(const std::string& input) { return looksLikePrimitiveSpec(input) && !std::filesystem::exists(input); }

// auto: sdm's primitives stand along z; mesh files mostly along y (glTF's convention, and that of
// the CGAL data set and most scans). The target decides when there is one: a fit lives in its
// target's frame.
UpAxis parseUp(const std::string& text, const RenderOptions& o) {
  if (text == "auto") return isPrimitiveInput(o.target.empty() ? o.mesh : o.target) ? UpAxis::Z : UpAxis::Y;
  if (text == "x") return UpAxis::X;
  if (text == "y") return UpAxis::Y;
  if (text == "z") return UpAxis::Z;
  throw InputError("--up: unknown axis '" + text + "' (auto, x, y or z)");
}

// The mesh to draw: a primitive, or any readable mesh with faces and finite coordinates (a broken
// fit is exactly what this command is for, so its topology is not checked).
Mesh readSubject(const std::string& input) {
  if (isPrimitiveInput(input)) return makePrimitive(parsePrimitiveSpec(input));
  Mesh mesh = readMesh(input);
  const MeshReport report = inspectMesh(mesh);
  if (report.faces == 0) throw InputError(input + ": no faces to draw (the mesh has " + std::to_string(report.vertices) + " vertices)");
  if (report.nonFiniteCoordinates > 0) throw InputError(firstProblemLine(report, input));
  return mesh;
}

struct LoadedTarget {
  Mesh mesh;  // drawn as the ghost (no triangles for a point cloud)
  std::unique_ptr<TargetSurface> primitive;  // a primitive's exact surface, when measured against
  std::optional<sdm::LoadedTarget> prepared;  // a target file, prepared as `sdm fit` prepares it

  /// The surface a fit moves on: the primitive, or the file's proxy.
  const TargetSurface& surface() const { return prepared ? *prepared->proxy : *primitive; }
  /// What distances are measured against: a prepared target's data where it has its own.
  const TargetSurface& measured() const { return prepared && prepared->data ? *prepared->data : surface(); }
};

// A primitive spec or any target file `sdm fit` takes (open, holed, dirty meshes, point clouds),
// prepared only when a colouring measures against it; a ghost may be any mesh.
LoadedTarget loadTarget(const std::string& input, bool measured) {
  LoadedTarget target;
  if (isPrimitiveInput(input)) {
    const PrimitiveSpec spec = parsePrimitiveSpec(input);
    target.mesh = makePrimitive(spec);
    if (measured) {
      const WeldedMesh welded = weld(target.mesh);
      target.primitive = std::make_unique<TargetSurface>(welded.positions, welded.triangles, makeAnalyticSurface(spec));
    }
    return target;
  }
  target.mesh = readMesh(input);
  const MeshReport report = inspectMesh(target.mesh);
  if (report.nonFiniteCoordinates > 0) throw InputError(firstProblemLine(report, input));
  if (measured) target.prepared = sdm::loadTarget(target.mesh, input, 0, 1);
  return target;
}

std::string countOf(std::size_t n, const char* what) { return std::to_string(n) + " " + what; }

void run(const RenderOptions& o) {
  const Colouring colouring = parseColouring(o.color);
  const UpAxis up = parseUp(o.up, o);
  const RendererChoice rendererChoice = o.renderer.empty() ? rendererChoiceFromEnvironment() : parseRendererChoice(o.renderer);
  const int columns = columnsFor(o.views), rows = (o.views + columns - 1) / columns;
  if (double(columns) * o.size * rows * o.size > double(1 << 27))
    throw InputError("--size: " + std::to_string(o.views) + " views of " + std::to_string(o.size) + " pixels would make a " +
                     std::to_string(columns * o.size) + "x" + std::to_string(rows * o.size) +
                     " picture; at most 134 million pixels");
  // Support is the mesh's own _SUPPORT attribute (a fit onto a prepared target), or measured
  // against a prepared --target.
  const bool measured = colouring != Colouring::Shaded && colouring != Colouring::Support;
  if (measured && o.target.empty())
    throw InputError("--color " + o.color + ": needs --target (the surface the mesh is measured against)");
  requirePngPath(o.output, "-o");
  checkOutputs({{"-o", o.output}}, {{"MESH", o.mesh}, {"--target", o.target}});

  const Mesh mesh = readSubject(o.mesh);
  const auto supportAttribute =
      std::find_if(mesh.scalars.begin(), mesh.scalars.end(), [](const ScalarAttribute& s) { return s.name == "_SUPPORT"; });
  if (colouring == Colouring::Support && o.target.empty() && supportAttribute == mesh.scalars.end())
    throw InputError("--color support: " + o.mesh +
                     " has no _SUPPORT attribute (a fit onto a scan or cloud has one); give --target to measure it");
  std::optional<LoadedTarget> target;
  if (!o.target.empty()) target = loadTarget(o.target, measured);

  RenderMesh subject{mesh.positions, mesh.triangles};
  std::vector<glm::vec3> colours;
  std::vector<std::uint8_t> flipped;
  std::optional<Image> legend;
  const int width = columns * o.size, textScale = textScaleFor(o.size);
  std::optional<ErrorColouring> error;
  if (colouring == Colouring::Error) {
    // Measured inside the faces too: a web between two limbs has its corners on the target.
    const TargetSurface& surface = target->measured();
    error = colourByError(mesh.positions, mesh.triangles,
                          [&](std::span<const glm::vec3> points) { return vertexDistances(points, surface); }, o.errorMax);
    subject = error->renderMesh();
    legend = colourBarLegend(width, textScale, error->scale, errorLegendTitle(error->largest, surface.diagonal()));
  } else if (colouring == Colouring::Labels) {
    const std::vector<float> distances = vertexDistances(mesh.positions, target->surface());
    std::size_t anchors = 0;
    colours = labelColours(distances, kAnchorFraction * target->surface().diagonal(), &anchors);
    subject.vertexColours = colours;
    subject.shading = 0.3f;
    legend = swatchLegend(width, textScale,
                          {{palette::kAnchor, countOf(anchors, "anchor")}, {palette::kFree, countOf(distances.size() - anchors, "free")}},
                          "vertices within 0.2% of the target diagonal are anchors");
  } else if (colouring == Colouring::Support && !o.target.empty()) {
    // Measured inside the faces too, against the data the fit would be measured against.
    const sdm::LoadedTarget prepared = sdm::loadTarget(o.target);
    const std::optional<DataReference> reference = prepared.dataReference();
    const TargetSurface& data = reference ? reference->data : *prepared.proxy;
    const DataReference own{data, *prepared.proxy, {}, 0.0f};
    const DataSupport support(reference ? *reference : own);
    error = colourByError(mesh.positions, mesh.triangles, [&](std::span<const glm::vec3> points) {
      std::vector<float> d(points.size());
      for (std::size_t i = 0; i < points.size(); ++i) d[i] = support.distance(points[i]);
      return d;
    }, o.errorMax);
    subject = error->renderMesh();
    legend = colourBarLegend(width, textScale, error->scale, supportLegendTitle(error->largest, data.diagonal()));
  } else if (colouring == Colouring::Support) {
    const std::vector<float>& values = supportAttribute->values;
    const float largest = values.empty() ? 0.0f : *std::max_element(values.begin(), values.end());
    const float scale = o.errorMax > 0.0f ? o.errorMax : defaultErrorScale(values);
    colours = errorColours(values, scale);
    subject.vertexColours = colours;
    subject.shading = 0.3f;
    legend = colourBarLegend(width, textScale, scale, supportLegendTitle(largest, 0.0f));
  } else if (colouring == Colouring::Flips) {
    // The rule of `sdm eval` and of the fit's report: against the data where there is data.
    const std::optional<DataReference> reference = target->prepared ? target->prepared->dataReference() : std::nullopt;
    const std::optional<DataSupport> support = reference ? std::optional<DataSupport>(std::in_place, *reference) : std::nullopt;
    const std::vector<std::uint32_t> list =
        classifyFaceOrientation(mesh.positions, mesh.triangles, target->surface(), support ? &*support : nullptr).flipped;
    flipped.assign(mesh.triangles.size(), 0);
    for (std::uint32_t f : list) flipped[f] = 1;
    subject.redFaces = flipped;
    subject.backFacesRed = false;  // red means flipped against the target here, nothing else
    legend = swatchLegend(width, textScale,
                          {{palette::kRed, countOf(list.size(), "flipped")},
                           {palette::kGrey, countOf(mesh.triangles.size() - list.size(), "not flipped")}},
                          "faces whose normal points against the target's");
  }

  RenderMesh ghost{};
  std::vector<glm::vec3> everything(mesh.positions.begin(), mesh.positions.end());
  if (target) {
    ghost = {target->mesh.positions, target->mesh.triangles};
    everything.insert(everything.end(), target->mesh.positions.begin(), target->mesh.positions.end());
  }
  const RenderScene scene{subject, target && !ghost.triangles.empty() ? &ghost : nullptr, frameAll(everything)};
  std::unique_ptr<Renderer> renderer = makeRenderer(rendererChoice);
  const Image image = renderFigure(*renderer, scene, standardViews(o.views, up), o.size, legend ? &*legend : nullptr);
  writePng(image, o.output);
  std::cerr << "sdm render: wrote " << o.output << " (" << image.width << "x" << image.height << ", " << renderer->name()
            << " renderer)\n";
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand("render", "Draw a mesh from standard views into a PNG (back-facing and flipped faces red)");
  command->add_option("MESH", o->mesh, "Mesh file or primitive")->required();
  command->add_option("-o,--output", o->output, "PNG file")->required();
  command->add_option("--target", o->target, "Target (mesh file, point cloud or primitive): drawn as a faint ghost, measured by --color");
  command->add_option("--views", o->views, "Number of views: front, side, top, three-quarter, back, bottom (default 4)")
      ->check(within(ranges::kViews));
  command->add_option("--size", o->size, "Pixels per view (default 512)")->check(within(ranges::kSize));
  command->add_option("--color", o->color,
                      "shaded (default), error (distance to --target), labels (anchor vs free vertices), flips "
                      "(faces flipped against --target) or support (distance to the nearest real data: the mesh's "
                      "_SUPPORT attribute, or measured against --target)");
  command->add_option("--up", o->up, "Axis pointing up in the pictures: auto (default: z for a primitive target or mesh, as sdm's primitives stand, else y as most mesh files), x, y or z");
  command->add_option("--renderer", o->renderer,
                      "auto (default: Vulkan when a device opens, else software), vulkan (fail without a device) or software; "
                      "default from SDM_RENDERER");
  command->add_option("--error-max", o->errorMax, "Distance at the top of the error colour bar (default 0: the largest measured)")
      ->check(within(ranges::kErrorMax));
  command->callback([o] { run(*o); });
}

}  // namespace sdm::cli
