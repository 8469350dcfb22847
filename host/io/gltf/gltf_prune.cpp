#include "io/gltf/gltf_prune.h"

#include <algorithm>
#include <array>
#include <functional>
#include <optional>
#include <string_view>

namespace sdm::gltf {
namespace {

using Json = nlohmann::ordered_json;

// Extensions that refer to no accessor and no bufferView (materials, textures, lights, and the
// quantization extension, which only widens the allowed component types).
constexpr std::array<std::string_view, 5> kSafeExtensionPrefixes = {"KHR_materials_", "KHR_texture_", "KHR_lights_punctual",
                                                                    "KHR_mesh_quantization", "EXT_texture_webp"};

bool onlySafeExtensions(const Json& document) {
  for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
    const auto it = document.find(list);
    if (it == document.end() || !it->is_array()) continue;
    for (const Json& name : *it) {
      if (!name.is_string()) return false;
      const std::string& text = name.get_ref<const std::string&>();
      const bool safe = std::any_of(kSafeExtensionPrefixes.begin(), kSafeExtensionPrefixes.end(),
                                    [&](std::string_view prefix) { return text.rfind(prefix, 0) == 0; });
      if (!safe) return false;
    }
  }
  return true;
}

// Calls `visit` on every JSON value that holds an accessor index.
void forEachAccessorReference(Json& document, const std::function<void(Json&)>& visit) {
  auto each = [](Json& parent, const char* key, auto&& f) {
    const auto it = parent.find(key);
    if (it == parent.end() || !it->is_array()) return;
    for (Json& item : *it) f(item);
  };
  auto visitIfIndex = [&](Json& value) {
    if (value.is_number_integer()) visit(value);
  };
  each(document, "meshes", [&](Json& mesh) {
    each(mesh, "primitives", [&](Json& primitive) {
      if (const auto attributes = primitive.find("attributes"); attributes != primitive.end() && attributes->is_object())
        for (auto& [name, value] : attributes->items()) visitIfIndex(value);
      if (const auto indices = primitive.find("indices"); indices != primitive.end()) visitIfIndex(*indices);
      each(primitive, "targets", [&](Json& target) {
        if (target.is_object())
          for (auto& [name, value] : target.items()) visitIfIndex(value);
      });
    });
  });
  each(document, "skins", [&](Json& skin) {
    if (const auto matrices = skin.find("inverseBindMatrices"); matrices != skin.end()) visitIfIndex(*matrices);
  });
  each(document, "animations", [&](Json& animation) {
    each(animation, "samplers", [&](Json& sampler) {
      for (const char* key : {"input", "output"})
        if (const auto it = sampler.find(key); it != sampler.end()) visitIfIndex(*it);
    });
  });
}

// Calls `visit` on every JSON value that holds a bufferView index (of the accessors and images).
void forEachViewReference(Json& document, const std::function<void(Json&)>& visit) {
  auto visitKey = [&](Json& parent, const char* key) {
    if (!parent.is_object()) return;
    const auto it = parent.find(key);
    if (it != parent.end() && it->is_number_integer()) visit(*it);
  };
  if (const auto accessors = document.find("accessors"); accessors != document.end() && accessors->is_array())
    for (Json& accessor : *accessors) {
      visitKey(accessor, "bufferView");
      if (const auto sparse = accessor.find("sparse"); sparse != accessor.end() && sparse->is_object())
        for (const char* part : {"indices", "values"})
          if (const auto it = sparse->find(part); it != sparse->end()) visitKey(*it, "bufferView");
    }
  if (const auto images = document.find("images"); images != document.end() && images->is_array())
    for (Json& image : *images) visitKey(image, "bufferView");
}

// Keeps the entries of `document[list]` marked in `used`, and returns old index -> new index
// (-1 for a dropped one).
std::vector<long> keepUsed(Json& document, const char* list, const std::vector<std::uint8_t>& used) {
  std::vector<long> remap(used.size(), -1);
  Json kept = Json::array();
  for (std::size_t i = 0; i < used.size(); ++i)
    if (used[i]) {
      remap[i] = long(kept.size());
      kept.push_back(std::move(document[list][i]));
    }
  document[list] = std::move(kept);
  return remap;
}

}  // namespace

std::vector<std::uint8_t> pruneUnusedData(Json& document, std::vector<std::uint8_t> bytes) {
  const auto accessors = document.find("accessors");
  const auto views = document.find("bufferViews");
  if (!onlySafeExtensions(document) || accessors == document.end() || !accessors->is_array() || views == document.end() ||
      !views->is_array())
    return bytes;
  // Which entries the references name; nothing when one names none (a document the reader
  // accepted has no such reference, and one that has it is left as it is).
  auto used = [&](std::size_t size, void (*forEach)(Json&, const std::function<void(Json&)>&)) {
    std::optional<std::vector<std::uint8_t>> marks(std::in_place, size, 0);
    forEach(document, [&](Json& value) {
      const auto index = value.get<long long>();
      if (!marks || index < 0 || std::size_t(index) >= size) marks.reset();
      else (*marks)[std::size_t(index)] = 1;
    });
    return marks;
  };
  const std::optional<std::vector<std::uint8_t>> usedAccessor = used(accessors->size(), forEachAccessorReference);
  if (!usedAccessor || !used(views->size(), forEachViewReference)) return bytes;
  const std::vector<long> accessorRemap = keepUsed(document, "accessors", *usedAccessor);
  forEachAccessorReference(document, [&](Json& value) { value = accessorRemap[std::size_t(value.get<long long>())]; });
  // Only the kept accessors' views count, so they are marked after the others are dropped.
  const std::vector<long> viewRemap = keepUsed(document, "bufferViews", *used(views->size(), forEachViewReference));
  forEachViewReference(document, [&](Json& value) { value = viewRemap[std::size_t(value.get<long long>())]; });

  // The kept views' bytes, in their order, each at a 4-byte boundary (as BufferBuilder::append).
  std::vector<std::uint8_t> packed;
  for (Json& view : document["bufferViews"]) {
    const std::size_t offset = view.value("byteOffset", std::size_t(0)), length = view.at("byteLength").get<std::size_t>();
    packed.resize((packed.size() + 3) & ~std::size_t(3), 0);
    view["byteOffset"] = packed.size();
    packed.insert(packed.end(), bytes.begin() + std::ptrdiff_t(offset), bytes.begin() + std::ptrdiff_t(offset + length));
  }
  return packed;
}

}  // namespace sdm::gltf
