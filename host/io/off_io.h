#pragma once
// OFF reading and writing. See mesh_io.h for the contract every format follows.
#include <filesystem>
#include <ostream>

#include "mesh/mesh.h"

namespace sdm {

Mesh readOff(const std::filesystem::path& path);
void writeOff(const Mesh& mesh, std::ostream& out);

}  // namespace sdm
