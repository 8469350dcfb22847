// Every glTF the writer produces (and every valid test asset) passes the Khronos glTF validator.
//
// The files are written here rather than collected from other tests' scratch folders: CTest runs
// each test case in its own process, possibly in parallel, so those folders may not exist yet.
#include <catch2/catch.hpp>

#include "io/gltf/gltf_test_assets.h"
#include "io/mesh_io.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test::gltf;

namespace {

struct Corpus {
  std::filesystem::path dir;
  std::vector<std::filesystem::path> files;

  /// Keeps `input` (a valid asset) and writes `mesh` as .gltf and .glb beside it.
  void writeBoth(const Mesh& mesh, const std::string& stem) {
    for (const char* extension : {".gltf", ".glb"}) {
      const auto path = dir / (stem + "-out" + extension);
      writeMesh(mesh, path);
      files.push_back(path);
    }
  }
  void readAndWrite(const std::filesystem::path& input, const std::string& stem) {
    files.push_back(input);
    writeBoth(readMesh(input), stem);
  }
};

void buildCorpus(Corpus& corpus) {
  const auto& dir = corpus.dir;
  for (const Packaging packaging : {Packaging::DataUri, Packaging::ExternalBin, Packaging::Glb}) {
    const std::string tag = packaging == Packaging::Glb       ? "glb"
                            : packaging == Packaging::DataUri ? "embedded"
                                                              : "external";
    corpus.readAndWrite(save(octahedronAsset(), dir, "octahedron-" + tag, packaging), "octahedron-" + tag);
    corpus.readAndWrite(saveRichAsset(dir, "rich-" + tag, packaging), "rich-" + tag);
  }
  for (const int indexType : {kUnsignedByte, kUnsignedInt, 0}) {
    OctahedronOptions options;
    options.indexType = indexType;
    const std::string stem = "indices-" + std::to_string(indexType);
    corpus.readAndWrite(save(octahedronAsset(options), dir, stem, Packaging::Glb), stem);
  }
  OctahedronOptions interleaved;
  interleaved.interleaved = true;
  corpus.readAndWrite(save(octahedronAsset(interleaved), dir, "interleaved", Packaging::Glb), "interleaved");
  OctahedronOptions quantized;
  quantized.quantized = true;
  corpus.readAndWrite(save(octahedronAsset(quantized), dir, "quantized", Packaging::Glb), "quantized");
  OctahedronOptions transformed;
  transformed.node = {{"translation", {1, 2, 3}},
                      {"rotation", {0.18257419, 0.36514837, 0.54772256, 0.73029674}},
                      {"scale", {-1.5, 0.5, 2}}};
  corpus.readAndWrite(save(octahedronAsset(transformed), dir, "transformed", Packaging::Glb), "transformed");

  // Moved vertices, a mesh shared by two nodes, scalars and new normals on a rich asset.
  AssetBuilder shared;
  const Json primitive = octahedronPrimitive(shared);
  shared.json["meshes"].push_back(Json::object({{"primitives", Json::array({primitive})}}));
  shared.addNode({{"mesh", 0}}, true);
  shared.addNode({{"mesh", 0}, {"translation", {0, 5, 0}}}, true);
  const auto sharedPath = save(shared, dir, "shared", Packaging::Glb);
  corpus.files.push_back(sharedPath);
  Mesh moved = readMesh(sharedPath);
  for (auto& p : moved.positions) p *= 1.5f;
  moved.scalars.push_back({"_ERROR", std::vector<float>(moved.vertexCount(), 0.5f)});
  corpus.writeBoth(moved, "shared-moved");
  Mesh rich = readMesh(saveRichAsset(dir, "rich-moved", Packaging::Glb));
  for (auto& p : rich.positions) p = p * 0.9f + glm::vec3(0.1f);
  rich.scalars.push_back({"_ERROR", std::vector<float>(rich.vertexCount(), -0.25f)});
  corpus.writeBoth(rich, "rich-moved");
  // Written back twice with no unknown extension: the replaced data is dropped (gltf_prune.h).
  Mesh known = readMesh(saveRichAsset(dir, "rich-known", Packaging::Glb, false));
  for (auto& p : known.positions) p *= 1.01f;
  writeMesh(known, dir / "rich-known-once.glb");
  Mesh again = readMesh(dir / "rich-known-once.glb");
  for (auto& p : again.positions) p *= 1.01f;
  corpus.writeBoth(again, "rich-known-twice");
  // Changed UVs and colours written back into the source document.
  Mesh painted = readMesh(save(octahedronAsset(), dir, "painted", Packaging::Glb));
  for (auto& uv : painted.texcoords.at(0)) uv *= 0.5f;
  painted.colors.at(0)[0] = glm::vec4(0.5f);
  corpus.writeBoth(painted, "painted");

  // Meshes made in memory, and real ones from the CGAL data set.
  corpus.writeBoth(makeGridSphere(8, 12), "grid-small");
  corpus.writeBoth(makeGridSphere(300, 256), "grid-large");
  Mesh points = makeGridSphere(4, 4);
  points.triangles.clear();
  points.normals.clear();
  corpus.writeBoth(points, "points");
  for (const char* name : {"bunny00", "cow"}) corpus.writeBoth(readMesh(sdm::test::cgalMesh(name)), name);
}

}  // namespace

TEST_CASE("everything the glTF writer produces passes the Khronos validator", "[slow]") {
  const std::filesystem::path tool = std::filesystem::path(SDM_SOURCE_DIR) / "tools" / "gltf-validator";
  if (!std::filesystem::exists(tool / "node_modules" / "gltf-validator" / "package.json"))
    FAIL("the Khronos glTF validator is not installed in "
         << tool << ": run tools/setup (it runs npm install there)");

  Corpus corpus{sdm::test::scratchDir("gltf-validator"), {}};
  buildCorpus(corpus);
  std::string command = sdm::test::shellQuote(SDM_NODE_PATH) + " " + sdm::test::shellQuote((tool / "validate.mjs").string());
  for (const auto& file : corpus.files) {
    command += ' ';
    command += sdm::test::shellQuote(file.string());
  }
  const auto result = sdm::test::runCommand(command);
  INFO(result.out << result.err);
  CHECK(result.out.find(" 0 errors") != std::string::npos);
  REQUIRE(result.exitCode == 0);
}
