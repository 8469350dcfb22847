// PLY reading: header (ply_header.cpp), then the body in any of the three encodings into a
// PlyDocument, then the mesh from the document's vertex and face elements. Writing: ply_write.cpp.
#include "io/ply_io.h"

#include <cmath>
#include <limits>
#include <memory>

#include "io/byte_order.h"
#include "io/color_space.h"
#include "io/input/file_bytes.h"
#include "io/input/read_error.h"
#include "io/number_text.h"
#include "io/ply_document.h"
#include "io/ply_header.h"
#include "io/polygon_list.h"
#include "io/text_scanner.h"

namespace sdm {
namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

std::string instanceName(const PlyElement& element, std::uint64_t i) {
  return element.name + " " + std::to_string(i);
}

std::string endsIn(const PlyElement& element, std::uint64_t i) {
  return "file ends in " + instanceName(element, i) + " of " + std::to_string(element.count);
}

bool fitsType(double value, PlyType type) {
  switch (type) {
    case PlyType::Int8:
      return value >= -128 && value <= 127;
    case PlyType::UInt8:
      return value >= 0 && value <= 255;
    case PlyType::Int16:
      return value >= -32768 && value <= 32767;
    case PlyType::UInt16:
      return value >= 0 && value <= 65535;
    case PlyType::Int32:
      return value >= -2147483648.0 && value <= 2147483647.0;
    case PlyType::UInt32:
      return value >= 0 && value <= 4294967295.0;
    case PlyType::Float32:
    case PlyType::Float64:
      return true;
  }
  return false;
}

// Values of an ASCII body: whitespace-separated tokens, instances usually one per line.
class AsciiBody {
 public:
  AsciiBody(const std::filesystem::path& path, std::string_view text, std::size_t firstLine)
      : path_(path), tokens_(text, firstLine) {}

  double read(PlyType type, const PlyElement& element, std::uint64_t i) {
    std::string_view token;
    if (!tokens_.next(token)) endsEarly(element, i);
    double value = 0.0;
    if (type == PlyType::Float32) {
      float single = 0.0f;  // parsed as float so that float properties read back bit-exactly
      if (!parseFloat(token, single)) fail(quoted(token) + " is not a number", element, i);
      value = single;
    } else if (type == PlyType::Float64) {
      if (!parseDouble(token, value)) fail(quoted(token) + " is not a number", element, i);
    } else {
      std::int64_t integer = 0;
      if (parseSigned(token, integer)) {
        value = static_cast<double>(integer);
      } else if (!parseDouble(token, value) || value != std::floor(value)) {  // "255.0" is tolerated
        fail(quoted(token) + " is not an integer", element, i);
      }
      if (!fitsType(value, type)) fail(quoted(token) + " is out of range for its type", element, i);
    }
    return value;
  }

  // Tokens are read one at a time, so a long list cannot make the reader allocate ahead.
  bool canHold(double, PlyType) const { return true; }
  std::size_t bytesLeft() const { return tokens_.bytesLeft(); }
  [[noreturn]] void endsEarly(const PlyElement& element, std::uint64_t i) const {
    throwReadError(path_, endsIn(element, i), lineRef(tokens_.lineNumber()));
  }
  std::string where(const PlyElement& element, std::uint64_t i) const {
    return instanceName(element, i) + ", " + lineRef(tokens_.lineNumber());
  }
  [[noreturn]] void fail(const std::string& what, const PlyElement& element, std::uint64_t i) const {
    throwReadError(path_, what, where(element, i));
  }

 private:
  const std::filesystem::path& path_;
  TokenScanner tokens_;
};

class BinaryBody {
 public:
  BinaryBody(const std::filesystem::path& path, std::string_view bytes, bool bigEndian)
      : path_(path), bytes_(bytes), bigEndian_(bigEndian) {}

  double read(PlyType type, const PlyElement& element, std::uint64_t i) {
    const std::size_t size = plyTypeSize(type);
    if (bytes_.size() - position_ < size) endsEarly(element, i);
    const char* at = bytes_.data() + position_;
    position_ += size;
    switch (type) {
      case PlyType::Int8:
        return loadValue<std::int8_t>(at, bigEndian_);
      case PlyType::UInt8:
        return loadValue<std::uint8_t>(at, bigEndian_);
      case PlyType::Int16:
        return loadValue<std::int16_t>(at, bigEndian_);
      case PlyType::UInt16:
        return loadValue<std::uint16_t>(at, bigEndian_);
      case PlyType::Int32:
        return loadValue<std::int32_t>(at, bigEndian_);
      case PlyType::UInt32:
        return loadValue<std::uint32_t>(at, bigEndian_);
      case PlyType::Float32:
        return loadValue<float>(at, bigEndian_);
      case PlyType::Float64:
        return loadValue<double>(at, bigEndian_);
    }
    return 0.0;
  }

  bool canHold(double items, PlyType type) const {
    return items * static_cast<double>(plyTypeSize(type)) <= static_cast<double>(bytesLeft());
  }
  std::size_t bytesLeft() const { return bytes_.size() - position_; }
  [[noreturn]] void endsEarly(const PlyElement& element, std::uint64_t i) const {
    throwReadError(path_, endsIn(element, i));
  }
  std::string where(const PlyElement& element, std::uint64_t i) const { return instanceName(element, i); }
  [[noreturn]] void fail(const std::string& what, const PlyElement& element, std::uint64_t i) const {
    throwReadError(path_, what, where(element, i));
  }

 private:
  const std::filesystem::path& path_;
  std::string_view bytes_;
  std::size_t position_ = 0;
  bool bigEndian_;
};

// The face list, found before the body is read so that every face can be checked as it is read,
// while the reader still knows its line.
struct FaceIndexList {
  std::size_t element = kNone;
  std::size_t property = kNone;
  std::uint64_t vertexCount = 0;
};

template <typename Body>
void checkFace(const PlyProperty& list, std::uint64_t f, const FaceIndexList& faces,
               const PlyElement& element, const Body& body, std::vector<std::uint32_t>& corners,
               std::vector<std::uint32_t>& scratch) {
  const std::size_t begin = list.listOffsets[f], end = list.listOffsets[f + 1];
  auto face = [f] { return "face " + std::to_string(f); };  // only built for a message
  if (end - begin < 3)
    body.fail(face() + " has " + std::to_string(end - begin) + " vertices; a face needs at least 3", element,
              f);
  for (std::size_t c = begin; c < end; ++c) {
    const double index = list.values[c];  // a float list type could hold 2.5 or NaN
    if (!(index >= 0 && index < static_cast<double>(faces.vertexCount) && index == std::floor(index))) {
      std::string shown;
      appendDouble(shown, index);
      body.fail(face() + " uses vertex " + shown + " but the file has " + std::to_string(faces.vertexCount) +
                    " vertices",
                element, f);
    }
  }
  corners.clear();
  for (std::size_t c = begin; c < end; ++c) corners.push_back(static_cast<std::uint32_t>(list.values[c]));
  if (const auto vertex = revisitedVertex(corners, scratch))
    body.fail(face() + " comes back to vertex " + std::to_string(*vertex) +
                  " after leaving it; a polygon's corners must be distinct",
              element, f);
}

template <typename Body>
void readBody(PlyDocument& document, Body& body, const FaceIndexList& faces) {
  const bool ascii = document.encoding == PlyEncoding::Ascii;
  std::vector<std::uint32_t> corners, scratch;  // a face's, for checkFace
  for (std::size_t e = 0; e < document.elements.size(); ++e) {
    PlyElement& element = document.elements[e];
    if (element.properties.empty()) continue;  // nothing to read, however large the count

    // The header's count may lie: reserve one value per instance (or one list offset) only for
    // as many instances as the bytes left could hold (an instance takes at least 2 bytes per
    // property in ASCII, its scalars' and list counts' sizes in binary). A list's items reserve
    // nothing: their number is known only as they are read.
    std::size_t minimumBytes = 0;
    for (const PlyProperty& property : element.properties)
      minimumBytes += ascii ? 2 : plyTypeSize(property.isList() ? *property.listCountType : property.type);
    const std::size_t plausible = plausibleCount(element.count, body.bytesLeft(), minimumBytes);
    for (PlyProperty& property : element.properties) {
      if (property.isList()) {
        property.listOffsets.reserve(plausible + 1);
        property.listOffsets.push_back(0);
      } else {
        property.values.reserve(plausible);
      }
    }

    for (std::uint64_t i = 0; i < element.count; ++i) {
      for (PlyProperty& property : element.properties) {
        if (!property.isList()) {
          property.values.push_back(body.read(property.type, element, i));
          continue;
        }
        const double items = body.read(*property.listCountType, element, i);
        if (items < 0) body.fail("list '" + property.name + "' has a negative length", element, i);
        if (!body.canHold(items, property.type)) body.endsEarly(element, i);
        for (std::size_t k = 0; k < static_cast<std::size_t>(items); ++k)
          property.values.push_back(body.read(property.type, element, i));
        property.listOffsets.push_back(property.values.size());
      }
      if (e == faces.element)
        checkFace(element.properties[faces.property], i, faces, element, body, corners, scratch);
    }
  }
}

// Values of double properties beyond float's range become infinities (which validation reports),
// not undefined behaviour.
float toFloat(double value) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (value > kMax) return std::numeric_limits<float>::infinity();
  if (value < -kMax) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(value);
}

const PlyProperty* findScalar(const PlyElement& element, std::string_view name) {
  const PlyProperty* property = element.find(name);
  return property != nullptr && !property->isList() ? property : nullptr;
}

// 8-bit channels are 0..255, 16-bit ones 0..65535, floating-point ones 0..1.
float channelScale(const PlyProperty& channel) {
  if (!isPlyInteger(channel.type)) return 1.0f;
  return channel.type == PlyType::UInt16 || channel.type == PlyType::Int16 ? 1.0f / 65535.0f : 1.0f / 255.0f;
}

void readVertexAttributes(const std::filesystem::path& path, const PlyElement& vertices, Mesh& mesh) {
  const PlyProperty* x = findScalar(vertices, "x");
  const PlyProperty* y = findScalar(vertices, "y");
  const PlyProperty* z = findScalar(vertices, "z");
  if (!x || !y || !z) throwReadError(path, "the vertex element lacks one of the properties x, y, z");
  const std::size_t n = static_cast<std::size_t>(vertices.count);
  mesh.positions.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    mesh.positions[i] = glm::vec3(toFloat(x->values[i]), toFloat(y->values[i]), toFloat(z->values[i]));

  const PlyProperty* nx = findScalar(vertices, "nx");
  const PlyProperty* ny = findScalar(vertices, "ny");
  const PlyProperty* nz = findScalar(vertices, "nz");
  if (nx && ny && nz) {
    mesh.normals.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      mesh.normals[i] = glm::vec3(toFloat(nx->values[i]), toFloat(ny->values[i]), toFloat(nz->values[i]));
  }

  static constexpr std::pair<const char*, const char*> kTexcoordNames[] = {
      {"s", "t"}, {"u", "v"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
  for (const auto& [uName, vName] : kTexcoordNames) {
    const PlyProperty* u = findScalar(vertices, uName);
    const PlyProperty* v = findScalar(vertices, vName);
    if (!u || !v) continue;
    auto& texcoords = mesh.texcoords.emplace_back(n);
    // Mesh texture coordinates follow glTF (origin at the top left); PLY's v points up.
    for (std::size_t i = 0; i < n; ++i)
      texcoords[i] = glm::vec2(toFloat(u->values[i]), 1.0f - toFloat(v->values[i]));
    break;
  }

  for (const char* prefix : {"", "diffuse_"}) {
    const std::string p = prefix;
    const PlyProperty* red = findScalar(vertices, p + "red");
    const PlyProperty* green = findScalar(vertices, p + "green");
    const PlyProperty* blue = findScalar(vertices, p + "blue");
    const PlyProperty* alpha = findScalar(vertices, p + "alpha");
    if (!red || !green || !blue) continue;
    auto& colors = mesh.colors.emplace_back(n);
    for (std::size_t i = 0; i < n; ++i) {
      colors[i] = glm::vec4(srgbToLinear(toFloat(red->values[i]) * channelScale(*red)),
                            srgbToLinear(toFloat(green->values[i]) * channelScale(*green)),
                            srgbToLinear(toFloat(blue->values[i]) * channelScale(*blue)),
                            alpha ? toFloat(alpha->values[i]) * channelScale(*alpha) : 1.0f);
    }
    break;
  }
}

// A "tristrips" element (scanners and VCG write them): each list is strips of vertex indices
// separated by -1; a strip's i-th triangle is (v_i, v_{i+1}, v_{i+2}) with every other one turned
// so that all keep the strip's winding. Triangles that repeat a vertex only join strips.
void appendTriangleStrips(const std::filesystem::path& path, const PlyDocument& document, std::uint64_t vertexCount,
                          std::vector<glm::uvec3>& triangles) {
  const PlyElement* strips = document.find("tristrips");
  if (strips == nullptr) return;
  const PlyProperty* list = nullptr;
  for (const PlyProperty& property : strips->properties)
    if (property.isList() && (property.name == "vertex_indices" || property.name == "vertex_index")) list = &property;
  if (list == nullptr) {
    if (strips->count > 0) throwReadError(path, "the tristrips element has no vertex_indices list", lineRef(strips->lastHeaderLine + 1));
    return;
  }
  for (std::size_t s = 0; s + 1 < list->listOffsets.size(); ++s) {
    std::vector<std::uint32_t> strip;
    auto flush = [&] {
      for (std::size_t i = 0; i + 2 < strip.size(); ++i) {
        const glm::uvec3 t = i % 2 == 0 ? glm::uvec3(strip[i], strip[i + 1], strip[i + 2])
                                         : glm::uvec3(strip[i + 1], strip[i], strip[i + 2]);
        if (t.x != t.y && t.y != t.z && t.z != t.x) triangles.push_back(t);
      }
      strip.clear();
    };
    for (std::size_t c = list->listOffsets[s]; c < list->listOffsets[s + 1]; ++c) {
      const double index = list->values[c];
      if (index == -1.0) {
        flush();
        continue;
      }
      if (!(index >= 0 && index < double(vertexCount) && index == std::floor(index)))
        throwReadError(path, "tristrips " + std::to_string(s) + " uses vertex " + std::to_string(index) + " but the file has " +
                                 std::to_string(vertexCount) + " vertices");
      strip.push_back(std::uint32_t(index));
    }
    flush();
  }
}

}  // namespace

Mesh readPly(const std::filesystem::path& path) {
  const std::string file = readFileBytes(path);
  const std::string_view bytes = withoutUtf8Bom(file);
  auto document = std::make_shared<PlyDocument>();
  const PlyBodyStart start = parsePlyHeader(path, bytes, *document);

  const PlyElement* vertices = document->find("vertex");
  if (vertices == nullptr) throwReadError(path, "the header declares no vertex element");
  if (vertices->count > std::numeric_limits<std::uint32_t>::max())
    throwReadError(path, "header declares " + std::to_string(vertices->count) +
                             " vertices; at most 4294967295 are supported");
  FaceIndexList faces;
  faces.vertexCount = vertices->count;
  for (std::size_t e = 0; e < document->elements.size() && faces.element == kNone; ++e) {
    const PlyElement& element = document->elements[e];
    if (element.name != "face") continue;
    if (const PlyProperty* list = element.findFaceIndices()) {
      faces.element = e;
      faces.property = static_cast<std::size_t>(list - element.properties.data());
    } else if (element.count > 0) {
      throwReadError(path, "the face element has no vertex_indices list",
                     lineRef(element.lastHeaderLine + 1));
    }
  }

  const std::string_view body = bytes.substr(start.offset);
  if (document->encoding == PlyEncoding::Ascii) {
    AsciiBody reader(path, body, start.firstLine);
    readBody(*document, reader, faces);
  } else {
    BinaryBody reader(path, body, document->encoding == PlyEncoding::BinaryBigEndian);
    readBody(*document, reader, faces);
  }

  Mesh mesh;
  readVertexAttributes(path, *document->find("vertex"), mesh);
  if (faces.element != kNone) {
    const PlyProperty& list = document->elements[faces.element].properties[faces.property];
    std::vector<std::uint32_t> polygon;
    mesh.triangles.reserve(list.values.size() / 3);
    for (std::size_t f = 0; f + 1 < list.listOffsets.size(); ++f) {
      polygon.clear();
      for (std::size_t c = list.listOffsets[f]; c < list.listOffsets[f + 1]; ++c)
        polygon.push_back(static_cast<std::uint32_t>(list.values[c]));  // checked while read
      appendPolygonTriangles(polygon, mesh.positions, mesh.triangles);
    }
  }
  if (faces.element == kNone) appendTriangleStrips(path, *document, vertices->count, mesh.triangles);
  mesh.source = std::move(document);
  return mesh;
}

}  // namespace sdm
