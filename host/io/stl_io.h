#pragma once
// STL reading (ASCII and binary). STL repeats every corner, so vertices are welded by exact
// position on load. sdm does not write STL: it cannot carry the attributes sdm keeps.
#include <filesystem>

#include "mesh/mesh.h"

namespace sdm {

Mesh readStl(const std::filesystem::path& path);

}  // namespace sdm
