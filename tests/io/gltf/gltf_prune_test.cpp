// Writing a glTF back drops the accessors, bufferViews and bytes of the data it replaced: a fit of
// a fit is no larger than the fit, and everything else still points at its own data.
#include <catch2/catch.hpp>

#include "io/gltf/gltf_document.h"
#include "io/gltf/gltf_test_assets.h"
#include "io/mesh_io.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test::gltf;

namespace {

const tinygltf::Model& modelOf(const Mesh& mesh) { return dynamic_cast<const GltfDocument&>(*mesh.source).model; }

// The mesh read from `from`, moved a little, written to `to` and read back.
Mesh movedCopy(const std::filesystem::path& from, const std::filesystem::path& to) {
  Mesh mesh = readMesh(from);
  for (auto& p : mesh.positions) p *= 1.01f;
  mesh.scalars.push_back({"_ERROR", std::vector<float>(mesh.vertexCount(), 0.25f)});
  writeMesh(mesh, to);
  return readMesh(to);
}

}  // namespace

TEST_CASE("a glTF written back twice is no larger than written back once, and keeps its other data", "[io][gltf]") {
  const auto dir = sdm::test::scratchDir("gltf-prune");
  const auto source = saveRichAsset(dir, "rich", Packaging::Glb, false);
  const Mesh original = readMesh(source);
  const Mesh once = movedCopy(source, dir / "once.glb");
  const Mesh twice = movedCopy(dir / "once.glb", dir / "twice.glb");
  const auto& first = modelOf(once);
  const auto& second = modelOf(twice);
  CHECK(second.accessors.size() == first.accessors.size());
  CHECK(second.bufferViews.size() == first.bufferViews.size());
  CHECK(second.buffers.at(0).data.size() == first.buffers.at(0).data.size());
  CHECK(std::filesystem::file_size(dir / "twice.glb") <= std::filesystem::file_size(dir / "once.glb"));
  // The replaced POSITION, NORMAL and _ERROR accessors are gone: as many accessors as the source
  // had, plus one _ERROR per primitive.
  CHECK(first.accessors.size() == modelOf(original).accessors.size() + 2);

  // What the writer did not replace points at the source's very bytes after the renumbering.
  const auto& from = modelOf(original);
  checkKeptAttributes(from, second);
  for (std::size_t m = 0; m < from.meshes.size(); ++m) {
    const auto& before = from.meshes[m].primitives[0];
    const auto& after = second.meshes[m].primitives[0];
    REQUIRE(after.targets.size() == before.targets.size());
    for (std::size_t t = 0; t < before.targets.size(); ++t)
      CHECK(accessorBytes(second, after.targets[t].at("POSITION")) == accessorBytes(from, before.targets[t].at("POSITION")));
  }
  CHECK(accessorBytes(second, second.skins.at(0).inverseBindMatrices) == accessorBytes(from, from.skins.at(0).inverseBindMatrices));
  const auto& samplerBefore = from.animations.at(0).samplers.at(0);
  const auto& samplerAfter = second.animations.at(0).samplers.at(0);
  CHECK(accessorBytes(second, samplerAfter.input) == accessorBytes(from, samplerBefore.input));
  CHECK(accessorBytes(second, samplerAfter.output) == accessorBytes(from, samplerBefore.output));
  const auto& view = second.bufferViews.at(std::size_t(second.images.at(0).bufferView));
  const auto& data = second.buffers.at(0).data;
  CHECK(std::vector<std::uint8_t>(data.begin() + long(view.byteOffset), data.begin() + long(view.byteOffset + view.byteLength)) ==
        tinyPng());
  CHECK(twice.triangles == original.triangles);
}

TEST_CASE("a glTF with an extension the writer does not know keeps every accessor it had", "[io][gltf]") {
  // An unknown extension may refer to accessors or bufferViews: nothing is dropped or renumbered.
  const auto dir = sdm::test::scratchDir("gltf-prune-unknown");
  const auto source = saveRichAsset(dir, "rich", Packaging::Glb);
  const Mesh original = readMesh(source);
  const Mesh once = movedCopy(source, dir / "once.glb");
  const Mesh twice = movedCopy(dir / "once.glb", dir / "twice.glb");
  CHECK(modelOf(once).accessors.size() > modelOf(original).accessors.size() + 2);
  CHECK(modelOf(twice).accessors.size() > modelOf(once).accessors.size());
}
