// sdm primitive KIND [options] -o OUT: write a built-in shape.
#include <iostream>

#include "commands.h"
#include "core/errors.h"
#include "io/mesh_io.h"
#include "option_ranges.h"
#include "output_checks.h"
#include "primitives/primitives.h"

namespace sdm::cli {
namespace {

struct PrimitiveOptions {
  std::string kind;
  std::string output;
  // Kept as typed (after the range check) and passed on in the spec: no rounding on the way.
  std::optional<std::string> level, segments, resolution, radius, height;
  std::optional<std::string> radii, size, center;
};

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const auto& w : words) text += (text.empty() ? "" : "|") + w;
  return text;
}

}  // namespace

void addPrimitiveCommand(CLI::App& app) {
  auto o = std::make_shared<PrimitiveOptions>();
  CLI::App* command = app.add_subcommand("primitive", "Write a built-in shape: " + joined(primitiveKinds()));
  command->add_option("KIND", o->kind, "Shape, optionally with parameters: sphere, sphere:L5, cylinder:r=0.5,h=2")->required();
  command->add_option("-o,--output", o->output, "Output mesh file")->required();
  command->add_option("--level", o->level, "Icosphere subdivision level (sphere, ellipsoid): 10*4^L+2 vertices")
      ->check(within(ranges::kLevel));
  command->add_option("--radius", o->radius, "Radius (sphere, cylinder, capsule)")->check(within(ranges::kLength));
  command->add_option("--radii", o->radii, "Ellipsoid semi-axes AxBxC, each " + describe(ranges::kLength));
  command->add_option("--height", o->height, "Height along z (cylinder, capsule, humanoid)")->check(within(ranges::kLength));
  command->add_option("--size", o->size, "Edge lengths AxBxC (box) or body length (quadruped), each " + describe(ranges::kLength));
  command->add_option("--segments", o->segments, "Vertices around the axis (cylinder, capsule)")->check(within(ranges::kSegments));
  command->add_option("--resolution", o->resolution,
                      "Cells per edge (box: 1 to " + std::to_string(kMaxBoxResolution) + ") or grid cells across the height (humanoid, quadruped: " +
                          std::to_string(kMinImplicitResolution) + " to " + std::to_string(kMaxImplicitResolution) + ")")
      ->check(within(ranges::kResolution));
  command->add_option("--center", o->center,
                      "Centre XxYxZ, each coordinate at most " + std::to_string(int(kMaxCentreOffset)) +
                          " times the shape's smallest length from the origin");
  command->callback([o] {
    requireWritableMeshFormat(o->output);
    checkOutputs({{"-o", o->output}}, {});
    // Options given on the command line override the ones in the KIND string.
    std::string spec = o->kind;
    auto add = [&spec](const std::string& key, const std::string& value) {
      spec += (spec.find(':') == std::string::npos ? ":" : ",") + key + "=" + value;
    };
    if (o->level) add("level", *o->level);
    if (o->radius) add("radius", *o->radius);
    if (o->radii) add("radii", *o->radii);
    if (o->height) add("height", *o->height);
    if (o->size) add("size", *o->size);
    if (o->segments) add("segments", *o->segments);
    if (o->resolution) add("resolution", *o->resolution);
    if (o->center) add("center", *o->center);
    const Mesh mesh = makePrimitive(parsePrimitiveSpec(spec));
    writeMesh(mesh, o->output);
    std::cerr << "sdm primitive: wrote " << o->output << " (" << mesh.vertexCount() << " vertices, " << mesh.faceCount()
              << " faces)\n";
  });
}

}  // namespace sdm::cli
