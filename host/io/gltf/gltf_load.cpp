#include "io/gltf/gltf_load.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <new>
#include <system_error>

#include "core/errors.h"
#include "io/gltf/glb_container.h"
#include "io/gltf/gltf_message.h"
#include "io/gltf/gltf_preflight.h"
#include "io/gltf/gltf_uri.h"
#include "io/input/file_bytes.h"
#include "io/input/read_error.h"

namespace sdm::gltf {
namespace {

/// The file's bytes (regular files only, see readFileBytes), no larger than tinygltf can take.
std::string readBytes(const std::filesystem::path& path, const std::string& label) {
  std::string bytes = readFileBytes(path);
  // tinygltf takes sizes as unsigned int.
  if (bytes.size() >= std::numeric_limits<unsigned int>::max())
    throw InputError(label + ": " + std::to_string(bytes.size()) +
                     " bytes; glTF files of 4 GiB or more are not supported");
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
// current folder; only a file inside the asset's folder is what the asset means (gltf_uri.h), so
// nothing else is ever reported found or read. The preflight has already refused a uri that leads
// out; these keep tinygltf to the same rule whatever it asks for.
struct AssetFolder {
  std::string path;
  std::filesystem::path canonical;
};

bool existsInsideAsset(const std::string& path, void* user) {
  const auto& folder = *static_cast<const AssetFolder*>(user);
  std::error_code error;
  return isInsideAssetFolder(folder.path, folder.canonical, path) &&
         std::filesystem::is_regular_file(path, error);
}

std::string noExpansion(const std::string& path, void*) {
  return path;
}

bool readInsideAsset(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  const auto& folder = *static_cast<const AssetFolder*>(user);
  if (!isInsideAssetFolder(folder.path, folder.canonical, path)) {
    if (err != nullptr) *err = "not inside the asset's folder";
    return false;
  }
  try {
    const std::string bytes = readFileBytes(path);
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const InputError& error) {
    if (err != nullptr) *err = error.what();
    return false;
  }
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
  const std::string label = displayPath(path);
  const std::string file = readBytes(path, label);
  if (file.empty()) throw InputError(label + ": empty file");
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(file.data()), file.size());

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
    jsonText = withoutUtf8Bom(file);
    document->sourceFormat = MeshFormat::Gltf;
  }

  std::error_code error;
  AssetFolder folder;
  folder.path = std::filesystem::absolute(path, error).parent_path().string();
  folder.canonical = std::filesystem::weakly_canonical(folder.path, error);
  document->json = parseGltfJson(jsonText, label);
  checkRequiredExtensions(document->json, label);
  checkBuffers(document->json, folder.path, glb, chunks.bin.size(), label);
  checkImageUris(document->json, folder.path, label);

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&keepEncodedImage, nullptr);
  loader.SetFsCallbacks({&existsInsideAsset, &noExpansion, &readInsideAsset, &neverWrite, &folder});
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
