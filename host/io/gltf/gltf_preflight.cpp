#include "io/gltf/gltf_preflight.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <system_error>
#include <vector>

#include "core/errors.h"
#include "io/gltf/gltf_message.h"
#include "io/gltf/gltf_uri.h"

namespace sdm::gltf {
namespace {

using Json = nlohmann::ordered_json;

// tinygltf turns extras into its own Value type recursively, and nlohmann serializes recursively:
// a hostile file nested a million levels deep would overflow the stack. Real assets nest < 20.
constexpr int kMaxNesting = 256;

// Required extensions that sdm can read, or that do not touch geometry and are written back as
// they are (materials, textures, lights, metadata).
bool isHandledRequiredExtension(const std::string& name) {
  static const std::array<const char*, 6> handled = {"KHR_mesh_quantization", "KHR_texture_transform",
                                                     "KHR_texture_basisu",    "EXT_texture_webp",
                                                     "KHR_lights_punctual",   "KHR_xmp_json_ld"};
  if (name.rfind("KHR_materials_", 0) == 0) return true;
  return std::find(handled.begin(), handled.end(), name) != handled.end();
}

void checkNesting(std::string_view text, const std::string& label) {
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '{' || c == '[') {
      if (++depth > kMaxNesting)
        throw InputError(label + ": JSON nested deeper than " + std::to_string(kMaxNesting) +
                         " levels (byte " + std::to_string(i) + ")");
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
}

/// A non-negative integer property, or `fallback` when absent. Refuses other types and values past
/// 2^53 (beyond which a JSON number no longer names one integer).
std::uint64_t countProperty(const Json& object, const char* key, std::optional<std::uint64_t> fallback,
                            const std::string& where, const std::string& label) {
  const auto it = object.find(key);
  if (it == object.end()) {
    if (fallback) return *fallback;
    throw InputError(label + ": " + where + " has no " + key);
  }
  if (it->is_number_unsigned()) return it->get<std::uint64_t>();
  if (it->is_number_float()) {
    const double value = it->get<double>();
    if (value >= 0.0 && value <= 9007199254740992.0 && std::floor(value) == value)
      return static_cast<std::uint64_t>(value);
  }
  throw InputError(label + ": " + where + ": " + key + " is not a non-negative integer");
}

/// Bytes that tinygltf's base64 decoder yields: it stops at '=' or at the first other character.
std::uint64_t base64DecodedSize(std::string_view payload) {
  const auto isBase64 = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
  };
  std::uint64_t characters = 0;
  while (characters < payload.size() && isBase64(payload[characters])) ++characters;
  return characters / 4 * 3 + (characters % 4 ? characters % 4 - 1 : 0);
}

// The data-URI prefixes tinygltf decodes for buffers; anything else it would take for a file name.
std::optional<std::string_view> dataUriPayload(std::string_view uri) {
  for (std::string_view prefix :
       {"data:application/octet-stream;base64,", "data:application/gltf-buffer;base64,"}) {
    if (uri.substr(0, prefix.size()) == prefix) return uri.substr(prefix.size());
  }
  return std::nullopt;
}

void checkBuffer(const Json& buffer, std::size_t index, const std::filesystem::path& folder, bool isGlb,
                 std::size_t binSize, const std::string& label) {
  const std::string where = "buffer " + std::to_string(index);
  if (!buffer.is_object()) throw InputError(label + ": " + where + " is not a JSON object");
  const std::uint64_t byteLength = countProperty(buffer, "byteLength", std::nullopt, where, label);
  const auto uriIt = buffer.find("uri");
  if (uriIt == buffer.end()) {
    if (!isGlb)
      throw InputError(label + ": " + where + " has no uri (only a .glb can carry buffer data inline)");
    if (index != 0)
      throw InputError(label + ": " + where + " has no uri (only buffer 0 of a .glb is its BIN chunk)");
    if (byteLength > binSize)
      throw InputError(label + ": " + where + " declares " + std::to_string(byteLength) +
                       " bytes but the GLB BIN chunk has " + std::to_string(binSize));
    return;
  }
  if (!uriIt->is_string()) throw InputError(label + ": " + where + ": uri is not a string");
  const std::string uri = uriIt->get<std::string>();
  if (uri.rfind("data:", 0) == 0) {
    const auto payload = dataUriPayload(uri);
    if (!payload)
      throw InputError(
          label + ": " + where +
          " has a data URI sdm cannot decode (expected data:application/octet-stream;base64,...)");
    const std::uint64_t decoded = base64DecodedSize(*payload);
    if (decoded != byteLength)
      throw InputError(label + ": " + where + "'s data URI holds " + std::to_string(decoded) +
                       " bytes but its byteLength says " + std::to_string(byteLength));
    return;
  }
  const auto file = resolveAssetUri(folder, uri, where, label);
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (!std::filesystem::exists(status))
    throw InputError(label + ": " + where + " '" + printable(uri) + "' not found (looked for " +
                     printable(file.string(), 200) + ")");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(label + ": " + where + " '" + printable(uri) + "' is not a regular file");
  const std::uint64_t size = std::filesystem::file_size(file, error);
  if (error)
    throw InputError(label + ": " + where + " '" + printable(uri) + "' cannot be read: " + error.message());
  if (size != byteLength)
    throw InputError(label + ": " + where + " '" + printable(uri) + "' has " + std::to_string(size) +
                     " bytes but its byteLength says " + std::to_string(byteLength));
}

}  // namespace

Json parseGltfJson(std::string_view text, const std::string& label) {
  checkNesting(text, label);
  Json document;
  try {
    document = Json::parse(text.begin(), text.end());
  } catch (const Json::exception& error) {  // parse_error, and out_of_range for numbers like 1e99999
    std::string what = error.what();
    if (const auto end = what.find("] "); what.rfind("[json.exception", 0) == 0 && end != std::string::npos)
      what = what.substr(end + 2);
    throw InputError(label + ": malformed JSON: " + printable(what, 200));
  }
  if (!document.is_object()) throw InputError(label + ": not a glTF file (the JSON root is not an object)");
  const auto asset = document.find("asset");
  if (asset == document.end() || !asset->is_object() || !asset->contains("version") ||
      !(*asset)["version"].is_string())
    throw InputError(label + ": not a glTF file (no asset.version)");
  const std::string version = (*asset)["version"].get<std::string>();
  if (version.rfind("2.", 0) != 0)
    throw InputError(label + ": glTF version " + printable(version) + " (sdm reads glTF 2.0)");
  if (const auto minVersion = asset->find("minVersion");
      minVersion != asset->end() && minVersion->is_string()) {
    const std::string required = minVersion->get<std::string>();
    if (required != "2.0")
      throw InputError(label + ": the asset needs a glTF " + printable(required) +
                       " reader (sdm reads glTF 2.0)");
  }
  return document;
}

void checkRequiredExtensions(const Json& document, const std::string& label) {
  const auto required = document.find("extensionsRequired");
  if (required == document.end() || !required->is_array()) return;
  for (const auto& entry : *required) {
    if (!entry.is_string()) continue;
    const std::string name = entry.get<std::string>();
    if (isHandledRequiredExtension(name)) continue;
    std::string advice = "export the asset without it";
    if (name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression")
      advice = "export the asset without mesh compression";
    throw InputError(label + ": the asset requires extension " + printable(name) +
                     ", which sdm cannot decode (" + advice + ")");
  }
}

void checkImageUris(const Json& document, const std::filesystem::path& folder, const std::string& label) {
  const auto images = document.find("images");
  if (images == document.end() || !images->is_array()) return;
  for (std::size_t i = 0; i < images->size(); ++i) {
    const Json& image = (*images)[i];
    if (!image.is_object()) continue;
    const auto uri = image.find("uri");
    if (uri == image.end() || !uri->is_string()) continue;
    const std::string text = uri->get<std::string>();
    if (text.rfind("data:", 0) == 0) continue;  // decoded by tinygltf, or kept as written
    resolveAssetUri(folder, text, "image " + std::to_string(i), label);
  }
}

void checkBuffers(const Json& document, const std::filesystem::path& folder, bool isGlb, std::size_t binSize,
                  const std::string& label) {
  std::vector<std::uint64_t> bufferLengths;
  if (const auto buffers = document.find("buffers"); buffers != document.end()) {
    if (!buffers->is_array()) throw InputError(label + ": 'buffers' is not an array");
    for (std::size_t i = 0; i < buffers->size(); ++i) {
      checkBuffer((*buffers)[i], i, folder, isGlb, binSize, label);
      bufferLengths.push_back(countProperty((*buffers)[i], "byteLength", std::nullopt, "buffer", label));
    }
  }
  const auto views = document.find("bufferViews");
  if (views == document.end()) return;
  if (!views->is_array()) throw InputError(label + ": 'bufferViews' is not an array");
  for (std::size_t i = 0; i < views->size(); ++i) {
    const Json& view = (*views)[i];
    const std::string where = "bufferView " + std::to_string(i);
    if (!view.is_object()) throw InputError(label + ": " + where + " is not a JSON object");
    const std::uint64_t buffer = countProperty(view, "buffer", std::nullopt, where, label);
    if (buffer >= bufferLengths.size())
      throw InputError(label + ": " + where + " names buffer " + std::to_string(buffer) + ", but there are " +
                       std::to_string(bufferLengths.size()));
    const std::uint64_t offset = countProperty(view, "byteOffset", 0, where, label);
    const std::uint64_t length = countProperty(view, "byteLength", std::nullopt, where, label);
    if (offset > bufferLengths[buffer] || length > bufferLengths[buffer] - offset)
      throw InputError(label + ": " + where + " (bytes " + std::to_string(offset) + " to " +
                       std::to_string(offset + length) + ") runs past the end of buffer " +
                       std::to_string(buffer) + " (" + std::to_string(bufferLengths[buffer]) + " bytes)");
  }
}

}  // namespace sdm::gltf
