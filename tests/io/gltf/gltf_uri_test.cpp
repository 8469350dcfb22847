// A glTF's buffers and images are read only from inside the asset's folder: every other uri is
// refused in one line that says nothing about the file it names (not whether it exists, not its
// size), and nothing of that file reaches an output.
#include <catch2/catch.hpp>

#include "core/errors.h"
#include "io/gltf/gltf_message.h"
#include "io/gltf/gltf_test_assets.h"
#include "io/mesh_io.h"
#include "io/io_test_helpers.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test::gltf;
using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;

namespace {

/// The octahedron as asset/mesh.gltf with its buffer in asset/mesh.bin, and a file of the same
/// size outside the asset's folder (secret/mesh.bin, all 0x7F bytes): a uri that reached it
/// would pass every size check.
struct Layout {
  std::filesystem::path root, asset, secret;
  std::size_t bufferBytes = 0;
};

Layout makeLayout(const std::string& name) {
  Layout layout;
  layout.root = sdm::test::scratchDir(name);
  layout.asset = layout.root / "asset";
  std::filesystem::create_directories(layout.asset);
  std::filesystem::create_directories(layout.root / "secret");
  save(octahedronAsset(), layout.asset, "mesh", Packaging::ExternalBin);
  layout.bufferBytes = std::filesystem::file_size(layout.asset / "mesh.bin");
  layout.secret = layout.root / "secret" / "mesh.bin";
  sdm::test::writeFile(layout.secret, std::string(layout.bufferBytes, '\x7f'));
  return layout;
}

/// asset/NAME.gltf: the octahedron with the given buffer uri, and an image with `imageUri`.
std::filesystem::path withUris(const Layout& layout, const std::string& name, const std::string& bufferUri,
                               const std::string& imageUri = "") {
  Json json = readDocumentJson(layout.asset / "mesh.gltf");
  json["buffers"][0]["uri"] = bufferUri;
  if (!imageUri.empty()) {
    json["images"] = Json::array({Json::object({{"uri", imageUri}})});
    json["textures"] = Json::array({Json::object({{"source", 0}})});
    json["materials"] =
        Json::array({Json::object({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}})});
    json["meshes"][0]["primitives"][0]["material"] = 0;
  }
  const auto path = layout.asset / (name + ".gltf");
  sdm::test::writeFile(path, json.dump());
  return path;
}

std::string refusal(const std::filesystem::path& path) {
  INFO(path);
  return sdm::test::inputErrorOf([&] { readMesh(path); });
}

/// The refusal must name the file and the uri, and nothing about what lies outside.
void requireRefusedUri(const std::filesystem::path& path, const std::string& what, std::size_t secretBytes) {
  const std::string message = refusal(path);
  INFO(message);
  CHECK_THAT(message, Contains(path.string() + ": " + what + "'s uri '"));
  CHECK_THAT(message, Contains("is refused: sdm reads only files inside the asset's folder"));
  CHECK(message.find(std::to_string(secretBytes)) == std::string::npos);
  CHECK(message.find("not found") == std::string::npos);
  CHECK(message.find("looked for") == std::string::npos);
}

}  // namespace

TEST_CASE("glTF uris: a buffer outside the asset's folder is refused, however it is written") {
  const Layout layout = makeLayout("gltf-uri-buffer");
  const std::string secret = layout.secret.string();
  for (const std::string& uri :
       {std::string("../secret/mesh.bin"), std::string("%2e%2e/secret/mesh.bin"),
        std::string("..%2Fsecret%2Fmesh.bin"), std::string("sub/../../secret/mesh.bin"),
        std::string("./../secret/mesh.bin"), secret, "file://" + secret, std::string("file:mesh.bin"),
        std::string("http://example.com/mesh.bin"), std::string("C:mesh.bin")}) {
    INFO("uri " << uri);
    requireRefusedUri(withUris(layout, "escape", uri), "buffer 0", layout.bufferBytes);
  }
}

TEST_CASE("glTF uris: an absolute uri says the same whether its file exists or not") {
  const Layout layout = makeLayout("gltf-uri-absolute");
  const std::string there = layout.secret.string();
  const std::string missing = (layout.root / "secret" / "absent.bin").string();
  std::string a = refusal(withUris(layout, "there", there));
  std::string b = refusal(withUris(layout, "missing", missing));
  // The message shows a long uri cut short: each is replaced as it is shown.
  const auto shown = [](const std::string& uri) { return sdm::gltf::printable(uri); };
  a.replace(a.find(shown(there)), shown(there).size(), "URI");
  b.replace(b.find(shown(missing)), shown(missing).size(), "URI");
  a.replace(a.find("there.gltf"), 10, "X.gltf");
  b.replace(b.find("missing.gltf"), 12, "X.gltf");
  CHECK(a == b);
}

TEST_CASE("glTF uris: a link inside the folder that leads out is refused") {
  const Layout layout = makeLayout("gltf-uri-link");
  std::filesystem::create_symlink(layout.secret, layout.asset / "linked.bin");
  requireRefusedUri(withUris(layout, "link", "linked.bin"), "buffer 0", layout.bufferBytes);
  std::filesystem::create_directory_symlink(layout.root / "secret", layout.asset / "linked");
  requireRefusedUri(withUris(layout, "folder-link", "linked/mesh.bin"), "buffer 0", layout.bufferBytes);
}

TEST_CASE("glTF uris: an image outside the asset's folder is refused, and never reaches an output") {
  const Layout layout = makeLayout("gltf-uri-image");
  const auto png = tinyPng();
  sdm::test::writeFile(layout.root / "secret" / "photo.png", std::string(png.begin(), png.end()));
  const std::string photo = (layout.root / "secret" / "photo.png").string();
  for (const std::string& uri : {std::string("../secret/photo.png"), std::string("..%2fsecret%2fphoto.png"),
                                 std::string("%2E%2E/secret/photo.png"), photo, "file://" + photo,
                                 std::string("https://example.com/photo.png")}) {
    INFO("uri " << uri);
    const auto path = withUris(layout, "image", "mesh.bin", uri);
    requireRefusedUri(path, "image 0", png.size());
    const auto out = layout.root / "out.glb";
    const auto result = sdm::test::runSdm("convert " + sdm::test::shellQuote(path.string()) + " " +
                                          sdm::test::shellQuote(out.string()));
    CHECK(result.exitCode == 2);
    CHECK_FALSE(std::filesystem::exists(out));
  }
}

TEST_CASE("glTF uris: files inside the folder and data uris are read") {
  const Layout layout = makeLayout("gltf-uri-inside");
  std::filesystem::create_directories(layout.asset / "sub" / "deeper");
  std::filesystem::copy_file(layout.asset / "mesh.bin", layout.asset / "sub" / "mesh bin.bin");
  const auto png = tinyPng();
  sdm::test::writeFile(layout.asset / "sub" / "pixel.png", std::string(png.begin(), png.end()));
  for (const std::string& uri : {std::string("mesh.bin"), std::string("./mesh.bin"),
                                 std::string("sub/../mesh.bin"), std::string("sub/deeper/../../mesh.bin"),
                                 std::string("%6Desh.bin"), std::string("sub/mesh%20bin.bin")}) {
    INFO("uri " << uri);
    CHECK(readMesh(withUris(layout, "inside", uri)).vertexCount() == 6);
  }

  // The image travels into the output: read from inside the folder, written into the GLB.
  const auto path = withUris(layout, "textured", "mesh.bin", "sub/pixel.png");
  const auto out = layout.root / "textured.glb";
  const auto result = sdm::test::runSdm("convert " + sdm::test::shellQuote(path.string()) + " " +
                                        sdm::test::shellQuote(out.string()));
  INFO(result.err);
  REQUIRE(result.exitCode == 0);
  const std::string glb = sdm::test::readFile(out);
  CHECK(glb.find(std::string(png.begin(), png.end())) != std::string::npos);

  // A data uri is no file at all.
  const auto embedded = save(octahedronAsset(), layout.asset, "embedded", Packaging::DataUri);
  CHECK(readMesh(embedded).vertexCount() == 6);
  const auto rich = saveRichAsset(layout.asset, "rich", Packaging::DataUri);
  CHECK(readMesh(rich).vertexCount() > 0);
}
