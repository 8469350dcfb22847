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
};

}  // namespace sdm
