#pragma once
// What an OFF file holds beyond a triangle mesh: its polygons, per-vertex colours and texture
// coordinates, per-face colours, as written. writeOff gives them back around the new positions.
#include <cstdint>
#include <string>
#include <vector>

#include "io/polygon_list.h"
#include "mesh/mesh.h"

namespace sdm {

struct OffDocument final : SourceDocument {
  MeshFormat format() const override { return MeshFormat::Off; }

  bool hasColors = false;     // the header said C: vertex lines carry a colour
  bool hasTexcoords = false;  // the header said ST: vertex lines end with s t
  std::size_t vertexCount = 0;
  std::uint64_t edgeCount = 0;  // the header's third count, given back as read
  PolygonList polygons;
  /// Per vertex, the text after the position and normal (colour, texture coordinates, anything
  /// else), as written; empty when no vertex has any.
  std::vector<std::string> vertexExtras;
  /// Per face, the text after the vertex indices (usually a colour); empty when no face has any.
  std::vector<std::string> faceExtras;
};

}  // namespace sdm
