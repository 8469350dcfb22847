#pragma once
// What readGltf keeps of the input so that writeGltf can give it back whole.
//
// Two views of the same file are kept: the tinygltf::Model (resolved buffer bytes, the raw encoded
// bytes of every image, typed access for reading geometry) and the file's own JSON. The writer edits
// the JSON rather than re-serializing the Model because tinygltf 2.7's serializer drops properties
// it does not model (extensions on buffers, bufferViews, accessors, samplers and skins, sampler
// names, ...); editing the original keeps every property, known or not, in its original order.
#include <tiny_gltf.h>

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace sdm {

/// One drawn triangle primitive: primitive `primitive` of glTF mesh `mesh`, drawn by node `node`.
/// A glTF mesh drawn by two nodes gives two instances with their own vertices in the sdm Mesh.
struct GltfPrimitiveInstance {
  int node = -1;
  int mesh = -1;
  int primitive = -1;
  std::uint32_t firstVertex = 0;  // this instance's vertices in Mesh.positions
  std::uint32_t vertexCount = 0;  // the POSITION accessor's count
  std::uint32_t firstTriangle = 0;
  std::uint32_t triangleCount = 0;
  glm::dmat4 world{1.0};  // local -> world; positions in the Mesh are world = world * local
};

struct GltfDocument final : SourceDocument {
  MeshFormat sourceFormat = MeshFormat::Gltf;    // Gltf or Glb
  std::string label;                             // the input path, for messages
  tinygltf::Model model;                         // images hold their encoded bytes (image.as_is)
  nlohmann::ordered_json json;                   // the file's JSON, as written
  std::vector<GltfPrimitiveInstance> instances;  // in Mesh order
  std::vector<std::string> loadedScalars;        // custom attributes read into Mesh.scalars

  MeshFormat format() const override { return sourceFormat; }
};

}  // namespace sdm
