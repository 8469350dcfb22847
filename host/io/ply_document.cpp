#include "io/ply_document.h"

namespace sdm {

std::optional<PlyType> plyTypeFromName(std::string_view name) {
  // Both the original names and the sized ones of later PLY writers.
  if (name == "char" || name == "int8") return PlyType::Int8;
  if (name == "uchar" || name == "uint8") return PlyType::UInt8;
  if (name == "short" || name == "int16") return PlyType::Int16;
  if (name == "ushort" || name == "uint16") return PlyType::UInt16;
  if (name == "int" || name == "int32") return PlyType::Int32;
  if (name == "uint" || name == "uint32") return PlyType::UInt32;
  if (name == "float" || name == "float32") return PlyType::Float32;
  if (name == "double" || name == "float64") return PlyType::Float64;
  return std::nullopt;
}

const char* plyTypeName(PlyType type) {
  switch (type) {
    case PlyType::Int8:
      return "char";
    case PlyType::UInt8:
      return "uchar";
    case PlyType::Int16:
      return "short";
    case PlyType::UInt16:
      return "ushort";
    case PlyType::Int32:
      return "int";
    case PlyType::UInt32:
      return "uint";
    case PlyType::Float32:
      return "float";
    case PlyType::Float64:
      return "double";
  }
  return "float";
}

std::size_t plyTypeSize(PlyType type) {
  switch (type) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 0;
}

bool isPlyInteger(PlyType type) {
  return type != PlyType::Float32 && type != PlyType::Float64;
}

const PlyProperty* PlyElement::find(std::string_view propertyName) const {
  for (const PlyProperty& property : properties)
    if (property.name == propertyName) return &property;
  return nullptr;
}

const PlyProperty* PlyElement::findFaceIndices() const {
  if (name != "face") return nullptr;
  for (const PlyProperty& property : properties)
    if (property.isList() && (property.name == "vertex_indices" || property.name == "vertex_index"))
      return &property;
  return nullptr;
}

const PlyElement* PlyDocument::find(std::string_view elementName) const {
  for (const PlyElement& element : elements)
    if (element.name == elementName) return &element;
  return nullptr;
}

}  // namespace sdm
