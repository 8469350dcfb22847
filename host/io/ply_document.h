#pragma once
// A PLY file as read: its header lines and every value of every element, so that writePly can
// give back the same header, elements, property types and order around new positions.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh.h"

namespace sdm {

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

/// Reads "char", "int8", "uchar", "uint8", ... "float32", "double", "float64".
std::optional<PlyType> plyTypeFromName(std::string_view name);
/// The header name of a type as sdm writes it ("uchar", "float", ...).
const char* plyTypeName(PlyType type);
std::size_t plyTypeSize(PlyType type);
bool isPlyInteger(PlyType type);

enum class PlyEncoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;       // for a list, the type of its items
  std::optional<PlyType> listCountType;  // set for list properties
  bool isList() const { return listCountType.has_value(); }

  // Values are kept as double, which holds every PLY type exactly. A scalar property has one
  // value per element instance; a list's items lie back to back, instance i's from
  // listOffsets[i] to listOffsets[i + 1].
  std::vector<double> values;
  std::vector<std::size_t> listOffsets;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  std::size_t lastHeaderLine = 0;  // index in headerLines of its element line or last property line

  const PlyProperty* find(std::string_view propertyName) const;
  /// For the "face" element: its vertex_indices (or vertex_index) list, or null.
  const PlyProperty* findFaceIndices() const;
};

struct PlyDocument final : SourceDocument {
  MeshFormat format() const override { return MeshFormat::Ply; }

  PlyEncoding encoding = PlyEncoding::Ascii;
  std::vector<std::string> headerLines;  // "ply" to "end_header", as written, without line breaks
  std::vector<PlyElement> elements;

  const PlyElement* find(std::string_view elementName) const;
};

}  // namespace sdm
