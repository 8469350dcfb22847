#pragma once
// The text header of a PLY file ("ply" ... "end_header"), parsed into a document's elements and
// properties, still without values.
#include <cstddef>
#include <filesystem>
#include <string_view>

#include "io/ply_document.h"

namespace sdm {

struct PlyBodyStart {
  std::size_t offset = 0;     // first byte after the end_header line
  std::size_t firstLine = 1;  // its line number (for ASCII bodies)
};

/// Fills `document` (encoding, header lines, elements, properties) from the start of `bytes`.
/// Throws InputError naming the header line on anything unknown or malformed.
PlyBodyStart parsePlyHeader(const std::filesystem::path& path, std::string_view bytes, PlyDocument& document);

}  // namespace sdm
