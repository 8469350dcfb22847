// sdm render MESH [--target T] -o OUT.png: pictures of a mesh from standard views.
#include <iostream>

#include "commands.h"
#include "core/errors.h"
#include "io/atomic_file.h"
#include "io/mesh_io.h"
#include "mesh/weld.h"
#include "render/rasterizer.h"

namespace sdm::cli {

void addRenderCommand(CLI::App& app) {
  struct Options {
    std::string mesh, target, output;
    int views = 4, size = 512;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("render", "Render a mesh (and a faint target) from standard views into a PNG");
  command->add_option("MESH", o->mesh, "Mesh file")->required();
  command->add_option("-o,--output", o->output, "PNG file")->required();
  command->add_option("--target", o->target, "Target mesh drawn as a ghost");
  command->add_option("--views", o->views, "Number of views (front, side, top, three-quarter, back, bottom)");
  command->add_option("--size", o->size, "Pixels per view");
  command->callback([o] {
    if (o->size < 16 || o->size > 8192) throw InputError("--size: must be between 16 and 8192 pixels");
    refuseOverwritingInput(o->output, o->mesh);
    const Mesh mesh = readMesh(o->mesh);
    RenderMesh subject{mesh.positions, mesh.triangles, {}, {}};
    Mesh targetMesh;
    RenderMesh ghost{};
    if (!o->target.empty()) {
      targetMesh = readMesh(o->target);
      ghost = {targetMesh.positions, targetMesh.triangles, {}, {}};
    }
    std::vector<glm::vec3> all(mesh.positions.begin(), mesh.positions.end());
    all.insert(all.end(), targetMesh.positions.begin(), targetMesh.positions.end());
    const Image image = renderViews(subject, standardViews(o->views), frameAll(all), o->size, o->target.empty() ? nullptr : &ghost);
    writePng(image, o->output);
    std::cerr << "sdm render: wrote " << o->output << " (" << image.width << "x" << image.height << ")\n";
  });
}

}  // namespace sdm::cli
