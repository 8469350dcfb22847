#include "io/gltf/gltf_load.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <limits>
#include <new>
#include <system_error>

#include "core/errors.h"
#include "io/gltf/glb_container.h"
#include "io/gltf/gltf_message.h"
#include "io/gltf/gltf_preflight.h"

namespace sdm::gltf {
namespace {

std::vector<std::uint8_t> readBytes(const std::filesystem::path& path, const std::string& label) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw InputError(label + ": no such file");
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw InputError(label + ": cannot read: " + error.message());
  // tinygltf takes sizes as unsigned int.
  if (size >= std::numeric_limits<unsigned int>::max())
    throw InputError(label + ": " + std::to_string(size) +
                     " bytes; glTF files of 4 GiB or more are not supported");
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
    throw InputError(label + ": cannot read the file");
  return bytes;
}

bool hasGlbExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".glb";
}

// Image loader for tinygltf: keep the encoded bytes instead of decoding them, so that textures are
// written back exactly as they came (and no time is spent decoding what sdm never looks at).
// Images stored in a bufferView stay where they are: their bytes travel with the buffer.
bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  if (image->bufferView < 0 && bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

// File-system callbacks: tinygltf looks for an external file beside the asset and then in the
// current folder; only the first is what the asset means, so the second is never reported found.
struct AssetFolder {
  std::string path;
};

bool existsBesideAsset(const std::string& path, void* folder) {
  const std::string& prefix = static_cast<const AssetFolder*>(folder)->path;
  if (path.compare(0, prefix.size(), prefix) != 0) return false;
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}

std::string noExpansion(const std::string& path, void*) {
  return path;
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  return tinygltf::ReadWholeFile(out, err, path, nullptr);
}

bool neverWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err != nullptr) *err = "sdm does not write files through tinygltf";
  return false;
}

std::string firstLine(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  return line.empty() ? "tinygltf could not load the asset" : printable(line, 200);
}

/// tinygltf silently drops a primitive it cannot parse, which would shift every later primitive's
/// index away from the JSON that the writer edits; such a file is refused instead.
void requireAllPrimitivesParsed(const GltfDocument& document) {
  const auto meshes = document.json.find("meshes");
  if (meshes == document.json.end() || !meshes->is_array()) return;
  for (std::size_t m = 0; m < meshes->size() && m < document.model.meshes.size(); ++m) {
    const auto primitives = (*meshes)[m].find("primitives");
    const std::size_t declared =
        primitives != (*meshes)[m].end() && primitives->is_array() ? primitives->size() : 0;
    if (declared != document.model.meshes[m].primitives.size())
      throw InputError(document.label + ": mesh " + std::to_string(m) +
                       " has a malformed primitive (each needs an 'attributes' object of accessor indices)");
  }
}

}  // namespace

std::shared_ptr<GltfDocument> loadGltfDocument(const std::filesystem::path& path) {
  const std::string label = path.string();
  const std::vector<std::uint8_t> bytes = readBytes(path, label);
  if (bytes.empty()) throw InputError(label + ": empty file");

  auto document = std::make_shared<GltfDocument>();
  document->label = label;
  const bool glb = looksLikeGlb(bytes);
  GlbChunks chunks;
  std::string_view jsonText;
  if (glb) {
    chunks = parseGlb(bytes, label);
    jsonText = chunks.json;
    document->sourceFormat = MeshFormat::Glb;
  } else {
    if (hasGlbExtension(path)) throw InputError(label + ": not a GLB file (no 'glTF' magic at the start)");
    jsonText = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    document->sourceFormat = MeshFormat::Gltf;
  }

  std::error_code error;
  AssetFolder folder{std::filesystem::absolute(path, error).parent_path().string()};
  document->json = parseGltfJson(jsonText, label);
  checkRequiredExtensions(document->json, label);
  checkBuffers(document->json, folder.path, glb, chunks.bin.size(), label);

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&keepEncodedImage, nullptr);
  loader.SetFsCallbacks({&existsBesideAsset, &noExpansion, &readWholeFile, &neverWrite, &folder});
  std::string err, warn;
  bool loaded = false;
  try {
    loaded =
        glb ? loader.LoadBinaryFromMemory(&document->model, &err, &warn, chunks.container.data(),
                                          static_cast<unsigned int>(chunks.container.size()), folder.path)
            : loader.LoadASCIIFromString(&document->model, &err, &warn, jsonText.data(),
                                         static_cast<unsigned int>(jsonText.size()), folder.path);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& failure) {
    throw InputError(label + ": " + firstLine(failure.what()));
  }
  if (!loaded) throw InputError(label + ": " + firstLine(err));
  requireAllPrimitivesParsed(*document);
  return document;
}

}  // namespace sdm::gltf
