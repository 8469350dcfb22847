#pragma once
// What both glTF writers share: the checks a Mesh must pass to become valid glTF, normal
// clean-up, and the final .glb / self-contained .gltf output.
#include <cstdint>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "mesh/mesh.h"

namespace sdm::gltf {

struct GltfOutput {
  nlohmann::ordered_json document;  // without "buffers": emitGltf adds the one buffer
  std::vector<std::uint8_t> buffer;
};

/// Refuses a mesh that glTF cannot store (InputError: no vertices, NaN/Inf positions or scalars,
/// scalar names without the leading '_' glTF requires) or whose arrays disagree in length
/// (std::invalid_argument: a bug in the caller).
void checkWritable(const Mesh& mesh);

/// The scalars to write, one per name (the last one given wins).
std::vector<const ScalarAttribute*> distinctScalars(const Mesh& mesh);

/// A unit normal for glTF, which requires unit length: zero or non-finite vectors become +z.
glm::vec3 unitNormal(const glm::dvec3& normal);

/// Adds the buffer (as the GLB BIN chunk, or as a data URI) and writes the file.
void emitGltf(GltfOutput output, bool binary, std::ostream& out);

}  // namespace sdm::gltf
