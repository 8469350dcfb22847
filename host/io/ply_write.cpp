// PLY writing. A mesh read from a PLY file is written back through its document: the same header,
// elements, property types, encoding and order, with new x y z (and nx ny nz when the mesh has
// normals) and the mesh's scalars as extra float vertex properties. Any other mesh is written as
// binary little-endian with the generic attributes.
#include <cctype>
#include <cmath>
#include <deque>
#include <limits>

#include "io/byte_order.h"
#include "io/color_space.h"
#include "io/number_text.h"
#include "io/output_buffer.h"
#include "io/ply_document.h"
#include "io/ply_io.h"
#include "io/polygon_list.h"

namespace sdm {
namespace {

// One property as written: its shape (name, type, list or not) and where its values come from.
struct WrittenProperty {
  const PlyProperty* shape;
  const std::vector<double>* values;
};

struct WrittenElement {
  std::uint64_t count = 0;
  std::vector<WrittenProperty> properties;
};

// Brings a value into its property type's range: integers rounded and clamped, floats beyond
// float's range made infinite (a plain cast would be undefined behaviour).
double clampToType(double value, PlyType type) {
  if (type == PlyType::Float64) return value;
  if (type == PlyType::Float32) {
    constexpr double kMax = std::numeric_limits<float>::max();
    return value > kMax ? HUGE_VAL : value < -kMax ? -HUGE_VAL : value;
  }
  if (std::isnan(value)) return 0.0;
  value = std::round(value);
  switch (type) {
    case PlyType::Int8:
      return std::clamp(value, -128.0, 127.0);
    case PlyType::UInt8:
      return std::clamp(value, 0.0, 255.0);
    case PlyType::Int16:
      return std::clamp(value, -32768.0, 32767.0);
    case PlyType::UInt16:
      return std::clamp(value, 0.0, 65535.0);
    case PlyType::Int32:
      return std::clamp(value, -2147483648.0, 2147483647.0);
    case PlyType::UInt32:
      return std::clamp(value, 0.0, 4294967295.0);
    default:
      return value;
  }
}

class ValueEncoder {
 public:
  ValueEncoder(PlyEncoding encoding, std::string& out)
      : out_(out),
        ascii_(encoding == PlyEncoding::Ascii),
        bigEndian_(encoding == PlyEncoding::BinaryBigEndian) {}

  void put(double value, PlyType type) {
    value = clampToType(value, type);
    if (ascii_) {
      if (!first_) out_ += ' ';
      first_ = false;
      if (type == PlyType::Float32)
        appendFloat(out_, static_cast<float>(value));
      else if (type == PlyType::Float64)
        appendDouble(out_, value);
      else
        appendInteger(out_, static_cast<std::int64_t>(value));
      return;
    }
    switch (type) {
      case PlyType::Int8:
        storeValue(out_, static_cast<std::int8_t>(value), bigEndian_);
        break;
      case PlyType::UInt8:
        storeValue(out_, static_cast<std::uint8_t>(value), bigEndian_);
        break;
      case PlyType::Int16:
        storeValue(out_, static_cast<std::int16_t>(value), bigEndian_);
        break;
      case PlyType::UInt16:
        storeValue(out_, static_cast<std::uint16_t>(value), bigEndian_);
        break;
      case PlyType::Int32:
        storeValue(out_, static_cast<std::int32_t>(value), bigEndian_);
        break;
      case PlyType::UInt32:
        storeValue(out_, static_cast<std::uint32_t>(value), bigEndian_);
        break;
      case PlyType::Float32:
        storeValue(out_, static_cast<float>(value), bigEndian_);
        break;
      case PlyType::Float64:
        storeValue(out_, value, bigEndian_);
        break;
    }
  }

  void endInstance() {
    if (ascii_) out_ += '\n';
    first_ = true;
  }

 private:
  std::string& out_;
  bool ascii_;
  bool bigEndian_;
  bool first_ = true;
};

void writeBody(const std::vector<WrittenElement>& elements, PlyEncoding encoding, OutputBuffer& buffer) {
  ValueEncoder encoder(encoding, buffer.text());
  for (const WrittenElement& element : elements) {
    if (element.properties.empty()) continue;
    for (std::size_t i = 0; i < element.count; ++i) {
      for (const WrittenProperty& property : element.properties) {
        const PlyProperty& shape = *property.shape;
        if (!shape.isList()) {
          encoder.put((*property.values)[i], shape.type);
          continue;
        }
        const std::size_t begin = shape.listOffsets[i], end = shape.listOffsets[i + 1];
        encoder.put(static_cast<double>(end - begin), *shape.listCountType);
        for (std::size_t k = begin; k < end; ++k) encoder.put((*property.values)[k], shape.type);
      }
      encoder.endInstance();
      buffer.flushIfLarge();
    }
  }
}

/// Scalar names as PLY property names: lowercase, and nothing that would split the header line.
std::string propertyNameFor(const std::string& scalarName) {
  std::string name;
  for (unsigned char c : scalarName)
    name += std::isalnum(c) || c == '_' ? static_cast<char>(std::tolower(c)) : '_';
  return name.empty() ? "scalar" : name;
}

bool documentFits(const Mesh& mesh, const PlyDocument& document) {
  const PlyElement* vertices = document.find("vertex");
  if (vertices == nullptr || vertices->count != mesh.vertexCount()) return false;
  const PlyElement* faces = document.find("face");
  const PlyProperty* list = faces ? faces->findFaceIndices() : nullptr;
  if (list == nullptr || faces->count == 0) return mesh.triangles.empty();
  PolygonList polygons;
  polygons.indices.reserve(list->values.size());
  polygons.offsets.assign(list->listOffsets.begin(), list->listOffsets.end());
  for (double index : list->values) polygons.indices.push_back(static_cast<std::uint32_t>(index));
  return isTriangulationOf(mesh.triangles, polygons, mesh.positions);
}

void writeFromDocument(const Mesh& mesh, const PlyDocument& document, OutputBuffer& buffer) {
  const std::size_t n = mesh.vertexCount();
  const PlyElement* vertices = document.find("vertex");
  const bool normals = mesh.normals.size() == n;

  std::deque<std::vector<double>> columns;  // replaced and appended values (a deque keeps addresses)
  std::deque<PlyProperty> appendedShapes;
  std::vector<std::string> appendedLines;
  auto column = [&](auto valueOf) {
    std::vector<double>& values = columns.emplace_back(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = valueOf(i);
    return &values;
  };

  std::vector<WrittenElement> elements;
  for (const PlyElement& element : document.elements) {
    WrittenElement& written = elements.emplace_back();
    written.count = element.count;
    for (const PlyProperty& property : element.properties)
      written.properties.push_back({&property, &property.values});
    if (&element != vertices) continue;

    auto replace = [&](std::string_view name, const std::vector<double>* values) {
      for (WrittenProperty& property : written.properties)
        if (!property.shape->isList() && property.shape->name == name) property.values = values;
    };
    for (int axis = 0; axis < 3; ++axis) {
      replace(std::string(1, "xyz"[axis]), column([&](std::size_t i) { return mesh.positions[i][axis]; }));
      if (normals)
        replace(std::string("n") + "xyz"[axis], column([&](std::size_t i) { return mesh.normals[i][axis]; }));
    }
    for (const ScalarAttribute& scalar : mesh.scalars) {
      if (scalar.values.size() != n) continue;
      const std::string name = propertyNameFor(scalar.name);
      if (name == "x" || name == "y" || name == "z" || name == "nx" || name == "ny" || name == "nz") continue;
      const auto* values = column([&](std::size_t i) { return scalar.values[i]; });
      if (const PlyProperty* existing = element.find(name); existing != nullptr && !existing->isList()) {
        replace(name, values);  // written back into a file sdm wrote before: keep one property
        continue;
      }
      PlyProperty& shape = appendedShapes.emplace_back();
      shape.name = name;
      shape.type = PlyType::Float32;
      written.properties.push_back({&shape, values});
      appendedLines.push_back("property float " + name);
    }
  }

  std::string& text = buffer.text();
  for (std::size_t line = 0; line < document.headerLines.size(); ++line) {
    text += document.headerLines[line];
    text += '\n';
    if (line == vertices->lastHeaderLine)
      for (const std::string& appended : appendedLines) text += appended + '\n';
  }
  writeBody(elements, document.encoding, buffer);
}

void writeGeneric(const Mesh& mesh, OutputBuffer& buffer) {
  const std::size_t n = mesh.vertexCount();
  const bool normals = mesh.normals.size() == n;
  const bool texcoords = !mesh.texcoords.empty() && mesh.texcoords[0].size() == n;
  const bool colors = !mesh.colors.empty() && mesh.colors[0].size() == n;
  std::vector<std::pair<std::string, const ScalarAttribute*>> scalars;
  for (const ScalarAttribute& scalar : mesh.scalars)
    if (scalar.values.size() == n) scalars.emplace_back(propertyNameFor(scalar.name), &scalar);

  std::string& text = buffer.text();
  text += "ply\nformat binary_little_endian 1.0\ncomment written by sdm\n";
  text += "element vertex " + std::to_string(n) + "\n";
  text += "property float x\nproperty float y\nproperty float z\n";
  if (normals) text += "property float nx\nproperty float ny\nproperty float nz\n";
  if (texcoords) text += "property float s\nproperty float t\n";
  if (colors) text += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  for (const auto& [name, scalar] : scalars) text += "property float " + name + "\n";
  text += "element face " + std::to_string(mesh.faceCount()) + "\n";
  const bool signedIndices = n <= 2147483647u;
  text += signedIndices ? "property list uchar int vertex_indices\n"
                        : "property list uchar uint vertex_indices\n";
  text += "end_header\n";

  for (std::size_t v = 0; v < n; ++v) {
    for (int axis = 0; axis < 3; ++axis) storeValue(text, mesh.positions[v][axis], false);
    if (normals)
      for (int axis = 0; axis < 3; ++axis) storeValue(text, mesh.normals[v][axis], false);
    if (texcoords) {
      storeValue(text, mesh.texcoords[0][v].x, false);
      storeValue(text, 1.0f - mesh.texcoords[0][v].y, false);  // back to PLY's upward v
    }
    if (colors) {
      const glm::vec4& c = mesh.colors[0][v];
      for (float channel : {linearToSrgb(c.x), linearToSrgb(c.y), linearToSrgb(c.z), c.w})
        storeValue(text, unitToByte(channel), false);
    }
    for (const auto& [name, scalar] : scalars) storeValue(text, scalar->values[v], false);
    buffer.flushIfLarge();
  }
  for (const glm::uvec3& t : mesh.triangles) {
    storeValue(text, std::uint8_t{3}, false);
    for (int corner = 0; corner < 3; ++corner) storeValue(text, t[corner], false);
    buffer.flushIfLarge();
  }
}

}  // namespace

void writePly(const Mesh& mesh, std::ostream& out) {
  OutputBuffer buffer(out);
  const auto* document = dynamic_cast<const PlyDocument*>(mesh.source.get());
  if (document != nullptr && documentFits(mesh, *document))
    writeFromDocument(mesh, *document, buffer);
  else
    writeGeneric(mesh, buffer);
  buffer.flush();
}

}  // namespace sdm
