#pragma once
// The GLB container: a 12-byte header, a JSON chunk and an optional BIN chunk.
// (glTF 2.0 specification, "GLB File Format Specification").
#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

namespace sdm::gltf {

/// True when the bytes start with the GLB magic "glTF".
bool looksLikeGlb(std::span<const std::uint8_t> bytes);

struct GlbChunks {
  std::span<const std::uint8_t> container;  // the bytes the header's length covers
  std::string_view json;
  std::span<const std::uint8_t> bin;  // empty when the file has no BIN chunk
};

/// Checks the header and every chunk length against the file size before anything is read, so
/// that a truncated file or absurd declared lengths are refused without allocating.
/// Throws InputError "label: what is wrong".
GlbChunks parseGlb(std::span<const std::uint8_t> bytes, const std::string& label);

/// Writes a GLB with the given JSON text and binary buffer (either may need padding; this pads
/// JSON with spaces and BIN with zeros as the spec asks). Throws InputError past 4 GiB.
void writeGlb(std::ostream& out, std::string_view json, std::span<const std::uint8_t> bin);

}  // namespace sdm::gltf
