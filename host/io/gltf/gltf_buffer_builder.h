#pragma once
// Building the single binary buffer of a written glTF (GLB carries one BIN chunk, and one buffer
// keeps a self-contained .gltf to one data URI), with the bufferViews and accessors that point
// into it.
#include <cstdint>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <vector>

namespace sdm::gltf {

inline constexpr int kArrayBuffer = 34962;         // bufferView target: vertex attributes
inline constexpr int kElementArrayBuffer = 34963;  // bufferView target: indices

class BufferBuilder {
 public:
  explicit BufferBuilder(nlohmann::ordered_json& document) : document_(document) {}

  /// Appends bytes at the next 4-byte boundary (every glTF component is at most 4 bytes, so any
  /// accessor offset that was aligned inside its bufferView stays aligned); returns their offset.
  std::size_t append(std::span<const std::uint8_t> bytes);

  /// Appends bytes and adds a bufferView over them; returns the bufferView's index.
  int addView(std::span<const std::uint8_t> bytes, std::optional<int> target);

  /// A tightly packed float accessor (1 to 4 components) in its own bufferView. With `bounds`,
  /// min and max are computed from the values as stored (the spec requires them for POSITION).
  int addFloatAccessor(std::span<const float> values, int components, bool bounds);

  /// An index accessor: unsigned short when every index fits below 65535 (the restart value),
  /// unsigned int otherwise.
  int addIndexAccessor(std::span<const std::uint32_t> indices, std::uint32_t vertexCount);

  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  int addAccessor(nlohmann::ordered_json accessor);

  nlohmann::ordered_json& document_;
  std::vector<std::uint8_t> bytes_;
};

/// base64 for data URIs.
std::string base64Encode(std::span<const std::uint8_t> bytes);

}  // namespace sdm::gltf
