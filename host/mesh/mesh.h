#pragma once
// The in-memory triangle mesh every part of sdm works on.
//
// Vertices are the file's vertices, in file order (a glTF with UV seams keeps its split vertices);
// positions are in world space (glTF node transforms applied). Topology questions are asked of the
// position-welded mesh (see weld.h), so a seam does not make a closed mesh look open.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sdm {

enum class MeshFormat { Gltf, Glb, Obj, Ply, Off, Stl };

/// The parsed input file, kept so that writing back to the same format family loses nothing
/// (materials, textures, skins, extra properties, vertex and corner order). Each reader derives
/// its own document type; writers of other formats ignore it.
struct SourceDocument {
  virtual ~SourceDocument() = default;
  virtual MeshFormat format() const = 0;
};

/// An extra per-vertex scalar that sdm adds on output (e.g. "_ERROR", distance to the target).
struct ScalarAttribute {
  std::string name;
  std::vector<float> values;  // one per vertex
};

/// A glTF morph target: a displacement of every vertex (Blender imports it as a shape key).
struct MorphTarget {
  std::string name;
  std::vector<glm::vec3> positionDisplacements;  // one per vertex
};

struct Mesh {
  std::vector<glm::vec3> positions;   // one per vertex, world space
  std::vector<glm::uvec3> triangles;  // counter-clockwise seen from outside
  std::vector<glm::vec3> normals;     // empty, or one per vertex
  std::vector<std::vector<glm::vec2>> texcoords;  // TEXCOORD_n sets, each one per vertex
  std::vector<std::vector<glm::vec4>> colors;     // COLOR_n sets (linear RGBA), each one per vertex
  std::vector<ScalarAttribute> scalars;           // written by formats that can carry them
  std::vector<MorphTarget> morphTargets;          // written by glTF only (a mesh made in memory)
  std::string extrasJson;  // the glTF mesh's "extras": a JSON object's text, or empty; glTF only
  std::shared_ptr<const SourceDocument> source;   // null for meshes made in memory

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t faceCount() const { return triangles.size(); }
};

}  // namespace sdm
