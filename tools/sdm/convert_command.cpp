// sdm convert IN OUT: rewrite a mesh in another format, keeping every attribute the target
// format can carry (a glTF written back as glTF keeps everything).
#include <iostream>

#include "commands.h"
#include "io/attribute_loss.h"
#include "io/input/read_error.h"
#include "io/mesh_io.h"
#include "output_checks.h"

namespace sdm::cli {

void addConvertCommand(CLI::App& app) {
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("convert", "Convert a mesh between formats (.gltf .glb .obj .ply .off; STL read only)");
  command->add_option("IN", *in, "Input mesh")->required();
  command->add_option("OUT", *out, "Output mesh; its extension picks the format")->required();
  command->callback([in, out] {
    requireWritableMeshFormat(*out);  // refuse an unknown or read-only output format before reading anything
    checkOutputs({{"OUT", *out}}, {{"IN", *in}});
    const Mesh mesh = readMesh(*in);
    writeMesh(mesh, *out);
    const std::string leftOut = attributesLeftOutLine(mesh, displayPath(*out), formatFromPath(*out));
    if (!leftOut.empty()) std::cerr << "sdm convert: " << leftOut << "\n";
    std::cerr << "sdm convert: wrote " << *out << " (" << mesh.vertexCount() << " vertices, " << mesh.faceCount()
              << " faces)\n";
  });
}

}  // namespace sdm::cli
