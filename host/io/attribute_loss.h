#pragma once
// Which of a mesh's vertex attributes a file format cannot carry: sdm says so rather than drop
// them without a word (glTF carries every one; OBJ, OFF and PLY carry one texture set, one colour
// set and normals, and PLY the scalars too; only glTF carries morph targets).
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace sdm {

/// Names of the attributes of `mesh` that writing it as `format` leaves out, in glTF's terms
/// (TEXCOORD_1, COLOR_1, JOINTS_0, _ERROR..., and "morph targets (K)"); empty when it keeps them all.
std::vector<std::string> attributesLeftOut(const Mesh& mesh, MeshFormat format);

/// One line for stderr naming them, e.g. "fit.obj cannot carry TEXCOORD_1, _ERROR: left out
/// (.glb keeps them)", or empty when nothing is left out.
std::string attributesLeftOutLine(const Mesh& mesh, const std::string& outputName, MeshFormat format);

}  // namespace sdm
