#pragma once
// Dropping what a written-back glTF no longer uses: the accessors of the positions, normals and
// scalars a fit replaced, and their bufferViews and bytes, so that fitting a fit again gives a
// file of the same size rather than one that carries every earlier shape.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

namespace sdm::gltf {

/// Removes the accessors and bufferViews of `document` that nothing in it refers to, renumbering
/// the references, and returns `bytes` (its one buffer) with only the kept bufferViews' bytes,
/// each at a 4-byte boundary. A document that uses an extension not known to leave accessors and
/// bufferViews alone (one may refer to them in ways this does not read) is returned as it is.
std::vector<std::uint8_t> pruneUnusedData(nlohmann::ordered_json& document, std::vector<std::uint8_t> bytes);

}  // namespace sdm::gltf
