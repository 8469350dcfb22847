#pragma once
// Quoting text from a glTF file (URIs, names, versions) inside one-line error messages.
#include <string>
#include <string_view>

namespace sdm::gltf {

/// Control and non-ASCII bytes shown as '?', cut to `limit` characters with "...", so that a
/// hostile name cannot break the "file: what is wrong" line.
std::string printable(std::string_view text, std::size_t limit = 80);

}  // namespace sdm::gltf
