#include "io/gltf/glb_container.h"

#include <limits>

#include "core/errors.h"

namespace sdm::gltf {
namespace {

constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
constexpr std::size_t kHeaderSize = 12;
constexpr std::size_t kChunkHeaderSize = 8;

std::uint32_t readU32(std::span<const std::uint8_t> bytes, std::size_t offset) {
  // GLB is little-endian, like every machine sdm runs on; assembled byte by byte to stay portable.
  return std::uint32_t(bytes[offset]) | std::uint32_t(bytes[offset + 1]) << 8 |
         std::uint32_t(bytes[offset + 2]) << 16 | std::uint32_t(bytes[offset + 3]) << 24;
}

void writeU32(std::ostream& out, std::uint32_t value) {
  const char le[4] = {char(value & 0xFF), char(value >> 8 & 0xFF), char(value >> 16 & 0xFF),
                      char(value >> 24)};
  out.write(le, 4);
}

std::size_t padTo4(std::size_t size) {
  return (size + 3) & ~std::size_t(3);
}

}  // namespace

bool looksLikeGlb(std::span<const std::uint8_t> bytes) {
  return bytes.size() >= 4 && readU32(bytes, 0) == kMagic;
}

GlbChunks parseGlb(std::span<const std::uint8_t> bytes, const std::string& label) {
  const std::string fileSize = std::to_string(bytes.size());
  if (bytes.size() < kHeaderSize)
    throw InputError(label + ": truncated .glb: " + fileSize + " bytes, the GLB header alone needs 12");
  if (readU32(bytes, 0) != kMagic)
    throw InputError(label + ": not a GLB file (no 'glTF' magic at the start)");
  const std::uint32_t version = readU32(bytes, 4);
  if (version != 2)
    throw InputError(label + ": GLB container version " + std::to_string(version) + " (sdm reads glTF 2.0)");
  const std::uint64_t length = readU32(bytes, 8);
  if (length > bytes.size())
    throw InputError(label + ": truncated .glb: the header says " + std::to_string(length) +
                     " bytes, the file has " + fileSize);
  if (length < kHeaderSize + kChunkHeaderSize)
    throw InputError(label + ": truncated .glb: declared length " + std::to_string(length) +
                     " leaves no room for the JSON chunk");

  GlbChunks chunks;
  chunks.container = bytes.first(static_cast<std::size_t>(length));
  const std::uint64_t jsonLength = readU32(bytes, 12);
  const std::uint32_t jsonType = readU32(bytes, 16);
  if (jsonType != kJsonChunk) throw InputError(label + ": the first GLB chunk is not JSON (byte 16)");
  const std::uint64_t jsonEnd = kHeaderSize + kChunkHeaderSize + jsonLength;
  if (jsonLength == 0) throw InputError(label + ": the GLB JSON chunk is empty");
  if (jsonEnd > length)
    throw InputError(label + ": truncated .glb: the JSON chunk declares " + std::to_string(jsonLength) +
                     " bytes but only " + std::to_string(length - kHeaderSize - kChunkHeaderSize) +
                     " follow its header");
  chunks.json = std::string_view(reinterpret_cast<const char*>(bytes.data()) + 20, jsonLength);

  // The BIN chunk, when present, must come second; later chunks of unknown types are ignored.
  if (jsonEnd < length) {
    if (jsonEnd + kChunkHeaderSize > length)
      throw InputError(label + ": truncated .glb: a chunk header at byte " + std::to_string(jsonEnd) +
                       " is cut off");
    const std::uint64_t binLength = readU32(bytes, jsonEnd);
    const std::uint32_t binType = readU32(bytes, jsonEnd + 4);
    const std::uint64_t binStart = jsonEnd + kChunkHeaderSize;
    if (binStart + binLength > length)
      throw InputError(label + ": truncated .glb: the chunk at byte " + std::to_string(jsonEnd) +
                       " declares " + std::to_string(binLength) + " bytes but only " +
                       std::to_string(length - binStart) + " follow");
    if (binType == kBinChunk) chunks.bin = bytes.subspan(binStart, binLength);
  }
  return chunks;
}

void writeGlb(std::ostream& out, std::string_view json, std::span<const std::uint8_t> bin) {
  const std::uint64_t jsonPadded = padTo4(json.size());
  const std::uint64_t binPadded = padTo4(bin.size());
  const std::uint64_t total =
      kHeaderSize + kChunkHeaderSize + jsonPadded + (bin.empty() ? 0 : kChunkHeaderSize + binPadded);
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw InputError("cannot write .glb: " + std::to_string(total) +
                     " bytes exceeds the format's 4 GiB limit");

  writeU32(out, kMagic);
  writeU32(out, 2);
  writeU32(out, static_cast<std::uint32_t>(total));
  writeU32(out, static_cast<std::uint32_t>(jsonPadded));
  writeU32(out, kJsonChunk);
  out.write(json.data(), static_cast<std::streamsize>(json.size()));
  for (std::size_t i = json.size(); i < jsonPadded; ++i) out.put(' ');
  if (!bin.empty()) {
    writeU32(out, static_cast<std::uint32_t>(binPadded));
    writeU32(out, kBinChunk);
    out.write(reinterpret_cast<const char*>(bin.data()), static_cast<std::streamsize>(bin.size()));
    for (std::size_t i = bin.size(); i < binPadded; ++i) out.put('\0');
  }
}

}  // namespace sdm::gltf
