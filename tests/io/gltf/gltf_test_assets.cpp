#include "io/gltf/gltf_test_assets.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>
#include <stdexcept>

#include "support/test_support.h"

namespace sdm::test::gltf {
namespace {

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t triple = std::uint32_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) triple |= std::uint32_t(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) triple |= bytes[i + 2];
    out += alphabet[triple >> 18 & 63];
    out += alphabet[triple >> 12 & 63];
    out += i + 1 < bytes.size() ? alphabet[triple >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[triple & 63] : '=';
  }
  return out;
}

void appendU32(std::string& out, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) out += char(value >> (8 * i) & 0xFF);
}

std::vector<float> flatten(const std::vector<glm::vec3>& v) {
  std::vector<float> out;
  for (const auto& p : v) out.insert(out.end(), {p.x, p.y, p.z});
  return out;
}

}  // namespace

AssetBuilder::AssetBuilder() {
  json["asset"] = {{"version", "2.0"}, {"generator", "sdm tests"}};
  json["scene"] = 0;
  json["scenes"] = Json::array({Json::object({{"nodes", Json::array()}})});
}

int AssetBuilder::addView(const void* data, std::size_t size, std::optional<int> target, int byteStride) {
  while (bin.size() % 4 != 0) bin.push_back(0);
  const std::size_t offset = bin.size();
  bin.resize(offset + size);
  std::memcpy(bin.data() + offset, data, size);
  Json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
  if (byteStride != 0) view["byteStride"] = byteStride;
  if (target) view["target"] = *target;
  json["bufferViews"].push_back(view);
  return int(json["bufferViews"].size() - 1);
}

int AssetBuilder::addAccessor(int view, int componentType, std::size_t count, const std::string& type,
                              bool normalized, std::size_t byteOffset) {
  Json accessor = {{"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
  if (byteOffset != 0) accessor["byteOffset"] = byteOffset;
  if (normalized) accessor["normalized"] = true;
  json["accessors"].push_back(accessor);
  return int(json["accessors"].size() - 1);
}

int AssetBuilder::addFloats(const std::vector<float>& values, const std::string& type, bool bounds,
                            bool vertexData) {
  const std::size_t components = type == "SCALAR" ? 1
                                 : type == "VEC2" ? 2
                                 : type == "VEC3" ? 3
                                 : type == "VEC4" ? 4
                                                  : 16;
  const int view = addView(values, vertexData ? std::optional<int>(34962) : std::nullopt);
  const int accessor = addAccessor(view, kFloat, values.size() / components, type);
  if (bounds) {
    std::vector<double> low(components, INFINITY), high(components, -INFINITY);
    for (std::size_t i = 0; i < values.size(); ++i) {
      low[i % components] = std::min(low[i % components], double(values[i]));
      high[i % components] = std::max(high[i % components], double(values[i]));
    }
    json["accessors"][std::size_t(accessor)]["min"] = low;
    json["accessors"][std::size_t(accessor)]["max"] = high;
  }
  return accessor;
}

int AssetBuilder::addIndices(const std::vector<std::uint32_t>& indices, int componentType) {
  int view = 0;
  if (componentType == kUnsignedByte) {
    view = addView(std::vector<std::uint8_t>(indices.begin(), indices.end()), 34963);
  } else if (componentType == kUnsignedShort) {
    view = addView(std::vector<std::uint16_t>(indices.begin(), indices.end()), 34963);
  } else {
    view = addView(indices, 34963);
  }
  return addAccessor(view, componentType, indices.size(), "SCALAR");
}

int AssetBuilder::addNode(Json node, bool root) {
  json["nodes"].push_back(std::move(node));
  const int index = int(json["nodes"].size() - 1);
  if (root) json["scenes"][0]["nodes"].push_back(index);
  return index;
}

int AssetBuilder::addMeshNode(const Json& primitives, Json node) {
  json["meshes"].push_back(Json::object({{"primitives", primitives}}));
  node["mesh"] = json["meshes"].size() - 1;
  return addNode(std::move(node), true);
}

std::filesystem::path save(const AssetBuilder& asset, const std::filesystem::path& folder,
                           const std::string& stem, Packaging packaging) {
  Json json = asset.json;
  if (!asset.bin.empty()) {
    Json buffer = {{"byteLength", asset.bin.size()}};
    if (packaging == Packaging::DataUri)
      buffer["uri"] = "data:application/octet-stream;base64," + base64(asset.bin);
    if (packaging == Packaging::ExternalBin) {
      buffer["uri"] = stem + ".bin";
      writeFile(folder / (stem + ".bin"), std::string(asset.bin.begin(), asset.bin.end()));
    }
    json["buffers"] = Json::array({buffer});
  }
  if (packaging != Packaging::Glb) {
    const auto path = folder / (stem + ".gltf");
    writeFile(path, json.dump(2));
    return path;
  }
  std::string text = json.dump();
  while (text.size() % 4 != 0) text += ' ';
  std::vector<std::uint8_t> bin = asset.bin;
  while (bin.size() % 4 != 0) bin.push_back(0);
  std::string glb = "glTF";
  appendU32(glb, 2);
  appendU32(glb, std::uint32_t(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size())));
  appendU32(glb, std::uint32_t(text.size()));
  appendU32(glb, 0x4E4F534A);
  glb += text;
  if (!bin.empty()) {
    appendU32(glb, std::uint32_t(bin.size()));
    appendU32(glb, 0x004E4942);
    glb.append(bin.begin(), bin.end());
  }
  const auto path = folder / (stem + ".glb");
  writeFile(path, glb);
  return path;
}

std::vector<glm::vec3> octahedronPositions() {
  return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
}

std::vector<glm::uvec3> octahedronTriangles() {
  return {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
}

std::vector<glm::vec2> octahedronUvs() {
  return {{0.1f, 0.2f}, {0.3f, 0.7f}, {0.33333334f, 0.9f}, {0.0f, 1.0f}, {0.123456789f, 0.987654321f},
          {1.0f, 0.5f}};
}

std::vector<glm::vec4> octahedronColors() {
  return {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f, 0.5f}, {0.0f, 0.0f, 1.0f, 0.25f},
          {0.1f, 0.2f, 0.3f, 0.4f}, {0.7f, 0.7f, 0.7f, 1.0f}, {0.333f, 0.666f, 0.999f, 0.001f}};
}

AssetBuilder octahedronAsset(const OctahedronOptions& options) {
  AssetBuilder asset;
  std::vector<glm::vec3> positions = octahedronPositions();
  std::vector<glm::vec2> uvs = octahedronUvs();
  std::vector<glm::vec4> colors = octahedronColors();
  std::vector<std::uint32_t> indices;
  for (const auto& t : octahedronTriangles()) indices.insert(indices.end(), {t.x, t.y, t.z});
  if (options.indexType == 0) {  // one vertex per corner, in triangle order
    std::vector<glm::vec3> p;
    std::vector<glm::vec2> uv;
    std::vector<glm::vec4> c;
    for (std::uint32_t i : indices) {
      p.push_back(positions[i]);
      uv.push_back(uvs[i]);
      c.push_back(colors[i]);
    }
    positions = p;
    uvs = uv;
    colors = c;
  }
  const std::size_t n = positions.size();
  Json attributes;
  Json node = options.node;
  if (options.quantized) {
    // KHR_mesh_quantization: positions as shorts (x1000, padded to 8 bytes), normals as normalized
    // bytes (padded to 4), UVs as normalized unsigned shorts; the node scale undoes the x1000.
    std::vector<std::int16_t> p(4 * n, 0);
    std::vector<std::int8_t> normal(4 * n, 0);
    std::vector<std::uint16_t> uv(2 * n);
    for (std::size_t v = 0; v < n; ++v) {
      for (int c = 0; c < 3; ++c) {
        p[4 * v + std::size_t(c)] = std::int16_t(std::lround(positions[v][c] * 1000.0f));
        normal[4 * v + std::size_t(c)] = std::int8_t(std::lround(positions[v][c] * 127.0f));
      }
      uv[2 * v] = std::uint16_t(std::lround(uvs[v].x * 65535.0f));
      uv[2 * v + 1] = std::uint16_t(std::lround(uvs[v].y * 65535.0f));
    }
    const int position = asset.addAccessor(asset.addView(p, 34962, 8), kShort, n, "VEC3");
    asset.json["accessors"][std::size_t(position)]["min"] = {-1000, -1000, -1000};
    asset.json["accessors"][std::size_t(position)]["max"] = {1000, 1000, 1000};
    attributes["POSITION"] = position;
    attributes["NORMAL"] = asset.addAccessor(asset.addView(normal, 34962, 4), kByte, n, "VEC3", true);
    attributes["TEXCOORD_0"] = asset.addAccessor(asset.addView(uv, 34962), kUnsignedShort, n, "VEC2", true);
    node["scale"] = {0.001, 0.001, 0.001};
    asset.json["extensionsUsed"] = {"KHR_mesh_quantization"};
    asset.json["extensionsRequired"] = {"KHR_mesh_quantization"};
  } else if (options.interleaved) {
    std::vector<float> interleaved;
    for (const auto& p : positions)
      interleaved.insert(interleaved.end(), {p.x, p.y, p.z, p.x, p.y, p.z, 0.0f, 0.0f});
    const int view = asset.addView(interleaved, 34962, 32);
    const int position = asset.addAccessor(view, kFloat, n, "VEC3");
    asset.json["accessors"][std::size_t(position)]["min"] = {-1, -1, -1};
    asset.json["accessors"][std::size_t(position)]["max"] = {1, 1, 1};
    attributes["POSITION"] = position;
    attributes["NORMAL"] = asset.addAccessor(view, kFloat, n, "VEC3", false, 12);
  } else {
    attributes["POSITION"] = asset.addFloats(flatten(positions), "VEC3", true);
    attributes["NORMAL"] = asset.addFloats(flatten(positions), "VEC3");
  }
  if (options.uvs && !options.quantized) {
    std::vector<float> flat;
    for (const auto& uv : uvs) flat.insert(flat.end(), {uv.x, uv.y});
    attributes["TEXCOORD_0"] = asset.addFloats(flat, "VEC2");
  }
  if (options.colors) {
    std::vector<float> flat;
    for (const auto& c : colors) flat.insert(flat.end(), {c.x, c.y, c.z, c.w});
    attributes["COLOR_0"] = asset.addFloats(flat, "VEC4");
  }
  Json primitive = {{"attributes", attributes}, {"mode", 4}};
  if (options.indexType != 0) primitive["indices"] = asset.addIndices(indices, options.indexType);
  asset.addMeshNode(Json::array({primitive}), node);
  return asset;
}

Json octahedronPrimitive(AssetBuilder& asset, glm::vec3 shift) {
  std::vector<glm::vec3> positions = octahedronPositions();
  for (auto& p : positions) p += shift;
  std::vector<float> uv;
  for (const auto& t : octahedronUvs()) uv.insert(uv.end(), {t.x, t.y});
  std::vector<std::uint32_t> indices;
  for (const auto& t : octahedronTriangles()) indices.insert(indices.end(), {t.x, t.y, t.z});
  Json attributes = {{"POSITION", asset.addFloats(flatten(positions), "VEC3", true)},
                     {"NORMAL", asset.addFloats(flatten(octahedronPositions()), "VEC3")},
                     {"TEXCOORD_0", asset.addFloats(uv, "VEC2")}};
  return {{"attributes", attributes}, {"indices", asset.addIndices(indices, kUnsignedShort)}, {"mode", 4}};
}

std::vector<std::uint8_t> tinyPng() {
  return {0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A, 0x00, 0x00, 0x00, 0x0D, 0x49, 0x48,
          0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00,
          0x00, 0x1F, 0x15, 0xC4, 0x89, 0x00, 0x00, 0x00, 0x0D, 0x49, 0x44, 0x41, 0x54, 0x78,
          0x9C, 0x63, 0xF8, 0xCF, 0xC0, 0xF0, 0x1F, 0x00, 0x05, 0x00, 0x01, 0xFF, 0x89, 0x99,
          0x3D, 0x1D, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4E, 0x44, 0xAE, 0x42, 0x60, 0x82};
}

std::filesystem::path saveRichAsset(const std::filesystem::path& folder, const std::string& stem,
                                    Packaging packaging, bool unknownExtension) {
  AssetBuilder asset;
  const std::size_t n = 6;
  Json primitive = octahedronPrimitive(asset);
  Json& attributes = primitive["attributes"];
  std::vector<float> tangents, weights, colors, temperature;
  for (std::size_t v = 0; v < n; ++v) {
    tangents.insert(tangents.end(), {0.0f, 0.0f, 0.0f, 1.0f});
    weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    temperature.push_back(20.0f + float(v) * 0.5f);
  }
  // Tangents must be unit vectors orthogonal to nothing in particular for the validator; use +z
  // for the x-axis vertices and +x elsewhere.
  for (std::size_t v = 0; v < n; ++v) tangents[4 * v + (v < 2 ? 2 : 0)] = 1.0f;
  for (const auto& c : octahedronColors()) colors.insert(colors.end(), {c.x, c.y, c.z, c.w});
  attributes["TANGENT"] = asset.addFloats(tangents, "VEC4");
  attributes["COLOR_0"] = asset.addFloats(colors, "VEC4");
  attributes["_TEMPERATURE"] = asset.addFloats(temperature, "SCALAR");
  attributes["JOINTS_0"] =
      asset.addAccessor(asset.addView(std::vector<std::uint8_t>(4 * n, 0), 34962), kUnsignedByte, n, "VEC4");
  attributes["WEIGHTS_0"] = asset.addFloats(weights, "VEC4");
  std::vector<float> displacement(3 * n, 0.0f);
  displacement[2] = 0.5f;  // vertex 0 moves along z
  primitive["targets"] =
      Json::array({Json::object({{"POSITION", asset.addFloats(displacement, "VEC3", true)}})});
  primitive["material"] = 0;
  primitive["extras"] = {{"primitiveNote", "kept"}};

  const std::vector<float> identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const int inverseBind = asset.addFloats(identity, "MAT4", false, false);
  const int times = asset.addFloats({0.0f, 1.0f}, "SCALAR", true, false);
  const int rotations = asset.addFloats({0, 0, 0, 1, 0, 0.70710677f, 0, 0.70710677f}, "VEC4", false, false);

  asset.json["meshes"].push_back(
      {{"name", "skinned"}, {"primitives", Json::array({primitive})}, {"weights", {0.5}}});
  // A second mesh, plain, drawn through a node hierarchy.
  const Json plain = octahedronPrimitive(asset);  // before taking asset.json["meshes"]: it adds keys
  asset.json["meshes"].push_back({{"name", "plain"}, {"primitives", Json::array({plain})}});
  const int joint = asset.addNode({{"name", "joint"}, {"rotation", {0, 0, 0, 1}}}, true);
  asset.addNode({{"name", "body"}, {"mesh", 0}, {"skin", 0}, {"extras", {{"id", 42}}}}, true);
  Json childNode = {{"name", "child"}, {"mesh", 1}, {"scale", {2, 2, 2}}};
  if (unknownExtension) childNode["extensions"] = {{"EXT_sdm_test", {{"x", 1}}}};
  const int child = asset.addNode(std::move(childNode), false);
  asset.addNode({{"name", "root"},
                 {"translation", {5, 0, 0}},
                 {"rotation", {0, 0.38268343, 0, 0.9238795}},
                 {"children", {child}}},
                true);
  asset.json["skins"] = Json::array(
      {Json::object({{"joints", {joint}}, {"inverseBindMatrices", inverseBind}, {"name", "skin"}})});
  asset.json["animations"] = Json::array({Json::object(
      {{"name", "turn"},
       {"channels",
        Json::array({Json::object({{"sampler", 0}, {"target", {{"node", joint}, {"path", "rotation"}}}})})},
       {"samplers", Json::array({Json::object(
                        {{"input", times}, {"output", rotations}, {"interpolation", "LINEAR"}})})}})});
  asset.json["materials"] = Json::array(
      {Json::object({{"name", "painted"},
                     {"pbrMetallicRoughness",
                      {{"baseColorFactor", {1.0, 0.5, 0.25, 1.0}}, {"baseColorTexture", {{"index", 0}}}}},
                     {"emissiveFactor", {1.0, 1.0, 1.0}},
                     {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 2.0}}}}},
                     {"extras", {{"note", "keep me"}}}})});
  asset.json["textures"] = Json::array({Json::object({{"sampler", 0}, {"source", 0}})});
  asset.json["samplers"] = Json::array(
      {Json::object({{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 33648}, {"name", "mirror"}})});
  // The image is a file beside the asset, or a data URI inside a self-contained one.
  const auto png = tinyPng();
  const std::string imageUri =
      packaging == Packaging::DataUri ? "data:image/png;base64," + base64(png) : stem + ".png";
  asset.json["images"] = Json::array({Json::object({{"uri", imageUri}, {"name", "pixel"}})});
  asset.json["extensionsUsed"] = {"KHR_materials_emissive_strength"};
  if (unknownExtension) asset.json["extensionsUsed"].push_back("EXT_sdm_test");
  asset.json["extras"] = {{"author", "sdm tests"}};
  if (packaging != Packaging::DataUri)
    writeFile(folder / (stem + ".png"), std::string(png.begin(), png.end()));
  return save(asset, folder, stem, packaging);
}

double signedVolume(const Mesh& mesh) {
  double volume = 0.0;
  for (const auto& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

/// The raw bytes of an accessor (tightly packed), for bit-exact comparisons.
std::vector<std::uint8_t> accessorBytes(const tinygltf::Model& model, int index) {
  const auto& accessor = model.accessors.at(std::size_t(index));
  const auto& view = model.bufferViews.at(std::size_t(accessor.bufferView));
  const std::size_t element =
      std::size_t(tinygltf::GetComponentSizeInBytes(std::uint32_t(accessor.componentType)) *
                  tinygltf::GetNumComponentsInType(std::uint32_t(accessor.type)));
  const std::size_t stride = view.byteStride ? view.byteStride : element;
  const auto& data = model.buffers.at(std::size_t(view.buffer)).data;
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = 0; i < accessor.count; ++i) {
    const auto* first = data.data() + view.byteOffset + accessor.byteOffset + i * stride;
    bytes.insert(bytes.end(), first, first + element);
  }
  return bytes;
}

void checkKeptAttributes(const tinygltf::Model& before, const tinygltf::Model& after) {
  REQUIRE(after.meshes.size() >= before.meshes.size());
  for (std::size_t m = 0; m < before.meshes.size(); ++m) {
    const auto& oldPrimitive = before.meshes[m].primitives.at(0);
    const auto& newPrimitive = after.meshes[m].primitives.at(0);
    for (const auto& [name, accessor] : oldPrimitive.attributes) {
      if (name == "POSITION" || name == "NORMAL") continue;
      INFO("mesh " << m << " attribute " << name);
      REQUIRE(newPrimitive.attributes.count(name) == 1);
      CHECK(accessorBytes(after, newPrimitive.attributes.at(name)) == accessorBytes(before, accessor));
    }
    CHECK(accessorBytes(after, newPrimitive.indices) == accessorBytes(before, oldPrimitive.indices));
  }
}

Json readDocumentJson(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  if (bytes.rfind("glTF", 0) != 0) return Json::parse(bytes);
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return Json::parse(bytes.substr(20, length));
}

Mesh makeGridSphere(int rings, int segments) {
  Mesh mesh;
  const double pi = 3.14159265358979323846;
  mesh.positions.push_back({0, 0, 1});
  for (int r = 1; r < rings; ++r) {
    const double theta = pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * pi * s / segments;
      mesh.positions.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                  std::cos(theta));
    }
  }
  mesh.positions.push_back({0, 0, -1});
  const auto ring = [&](int r, int s) { return std::uint32_t(1 + (r - 1) * segments + (s % segments)); };
  const std::uint32_t south = std::uint32_t(mesh.positions.size() - 1);
  for (int s = 0; s < segments; ++s) mesh.triangles.emplace_back(0, ring(1, s), ring(1, s + 1));
  for (int r = 1; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      mesh.triangles.emplace_back(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1));
      mesh.triangles.emplace_back(ring(r, s), ring(r + 1, s + 1), ring(r, s + 1));
    }
  }
  for (int s = 0; s < segments; ++s)
    mesh.triangles.emplace_back(ring(rings - 1, s), south, ring(rings - 1, s + 1));
  mesh.normals = mesh.positions;
  mesh.texcoords.resize(1);
  mesh.colors.resize(1);
  ScalarAttribute error{"_ERROR", {}};
  for (const auto& p : mesh.positions) {
    mesh.texcoords[0].emplace_back(0.5f + 0.5f * p.x, 0.5f + 0.5f * p.y);
    mesh.colors[0].emplace_back(0.5f + 0.5f * p.x, 0.5f + 0.5f * p.y, 0.5f + 0.5f * p.z, 1.0f);
    error.values.push_back(0.01f * p.z);
  }
  mesh.scalars.push_back(error);
  return mesh;
}

}  // namespace sdm::test::gltf
