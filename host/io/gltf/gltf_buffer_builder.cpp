#include "io/gltf/gltf_buffer_builder.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace sdm::gltf {
namespace {

constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kFloat = 5126;

const char* typeName(int components) {
  switch (components) {
    case 1:
      return "SCALAR";
    case 2:
      return "VEC2";
    case 3:
      return "VEC3";
    default:
      return "VEC4";
  }
}

template <class T>
std::span<const std::uint8_t> asBytes(std::span<const T> values) {
  return {reinterpret_cast<const std::uint8_t*>(values.data()), values.size_bytes()};
}

}  // namespace

std::size_t BufferBuilder::append(std::span<const std::uint8_t> bytes) {
  bytes_.resize((bytes_.size() + 3) & ~std::size_t(3), 0);
  const std::size_t offset = bytes_.size();
  bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
  return offset;
}

int BufferBuilder::addView(std::span<const std::uint8_t> bytes, std::optional<int> target) {
  nlohmann::ordered_json view = {{"buffer", 0}, {"byteOffset", append(bytes)}, {"byteLength", bytes.size()}};
  if (target) view["target"] = *target;
  auto& views = document_["bufferViews"];
  views.push_back(std::move(view));
  return int(views.size() - 1);
}

int BufferBuilder::addAccessor(nlohmann::ordered_json accessor) {
  auto& accessors = document_["accessors"];
  accessors.push_back(std::move(accessor));
  return int(accessors.size() - 1);
}

int BufferBuilder::addFloatAccessor(std::span<const float> values, int components, bool bounds) {
  const std::size_t stride = std::size_t(components);
  nlohmann::ordered_json accessor = {{"bufferView", addView(asBytes(values), kArrayBuffer)},
                                     {"componentType", kFloat},
                                     {"count", values.size() / stride},
                                     {"type", typeName(components)}};
  if (bounds) {
    std::vector<float> low(values.begin(), values.begin() + components);
    std::vector<float> high = low;
    for (std::size_t i = 0; i < values.size(); ++i) {
      low[i % stride] = std::min(low[i % stride], values[i]);
      high[i % stride] = std::max(high[i % stride], values[i]);
    }
    // float -> double is exact, and nlohmann prints doubles so that they read back exactly: the
    // validator compares these bounds with the stored floats bit for bit.
    accessor["min"] = std::vector<double>(low.begin(), low.end());
    accessor["max"] = std::vector<double>(high.begin(), high.end());
  }
  return addAccessor(std::move(accessor));
}

int BufferBuilder::addIndexAccessor(std::span<const std::uint32_t> indices, std::uint32_t vertexCount) {
  int view = 0;
  int componentType = kUnsignedInt;
  if (vertexCount <= std::numeric_limits<std::uint16_t>::max()) {
    std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
    view = addView(asBytes(std::span<const std::uint16_t>(narrow)), kElementArrayBuffer);
    componentType = kUnsignedShort;
  } else {
    view = addView(asBytes(indices), kElementArrayBuffer);
  }
  return addAccessor({{"bufferView", view},
                      {"componentType", componentType},
                      {"count", indices.size()},
                      {"type", "SCALAR"}});
}

std::string base64Encode(std::span<const std::uint8_t> bytes) {
  static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t triple =
        std::uint32_t(bytes[i]) << 16 | std::uint32_t(bytes[i + 1]) << 8 | bytes[i + 2];
    for (int shift = 18; shift >= 0; shift -= 6) out += alphabet[triple >> shift & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const std::uint32_t triple =
        std::uint32_t(bytes[i]) << 16 | (two ? std::uint32_t(bytes[i + 1]) << 8 : 0u);
    out += alphabet[triple >> 18 & 63];
    out += alphabet[triple >> 12 & 63];
    out += two ? alphabet[triple >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace sdm::gltf
