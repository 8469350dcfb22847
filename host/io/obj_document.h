#pragma once
// An OBJ file as read: its whole text, and where its `v` and `vn` lines are, so that writeObj can
// give the file back with new positions and normals and every other line (vt, f, o, g, s,
// usemtl, mtllib, comments) as written.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "io/polygon_list.h"
#include "mesh/mesh.h"

namespace sdm {

struct ObjDocument final : SourceDocument {
  MeshFormat format() const override { return MeshFormat::Obj; }

  /// A line of `text`: [begin, end), without its line break.
  struct Line {
    std::size_t begin = 0;
    std::size_t end = 0;
  };
  /// A `v` line; what follows x y z (w, a colour, a comment) is kept from `tailBegin` to `end`.
  struct PositionLine : Line {
    std::size_t tailBegin = 0;
  };

  std::string text;
  std::vector<PositionLine> positionLines;  // one per vertex, in file order
  std::vector<Line> normalLines;            // one per `vn`, in file order
  /// (vn, v) for every pair some face corner uses, sorted and without repeats: which vertices'
  /// new normals a `vn` line gets.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> normalUses;
  PolygonList polygons;  // the `f` lines' vertex indices (0-based), in file and corner order

  /// Where a vertex's corners carry different texture coordinates or normals (seams), the mesh
  /// has one vertex per distinct corner, as glTF exporters split them; empty when it does not.
  struct Split {
    std::vector<std::uint32_t> fileVertex;       // per mesh vertex: its `v` line
    std::vector<std::uint32_t> firstMeshVertex;  // per `v` line: its first mesh vertex
    PolygonList polygons;                        // the `f` lines over mesh vertices
  } split;
  bool isSplit() const { return !split.fileVertex.empty(); }
};

/// The mesh vertex that stands for a file's vertex (its `v` line, 0-based): the same index unless
/// the mesh was split at seams. `fileVertex` must be below fileVertexCount(mesh).
std::uint32_t meshVertexOfFileVertex(const Mesh& mesh, std::uint32_t fileVertex);
/// The file's vertex count (of `v` lines for an OBJ, else the mesh's).
std::size_t fileVertexCount(const Mesh& mesh);

}  // namespace sdm
