#include "io/off_io.h"

#include <limits>
#include <memory>

#include "io/color_space.h"
#include "io/input/file_bytes.h"
#include "io/input/read_error.h"
#include "io/number_text.h"
#include "io/off_document.h"
#include "io/output_buffer.h"
#include "io/text_scanner.h"

namespace sdm {
namespace {

// The optional fields a header keyword announces: [ST][C][N][4][n]OFF. Writers disagree on the
// order of the letters (CNOFF, NCOFF), so any order is accepted, each letter once.
struct OffLayout {
  bool texcoords = false;      // ST: s t at the end of each vertex line
  bool colors = false;         // C: a colour after the position (and normal)
  bool normals = false;        // N: a normal after the position
  bool homogeneous = false;    // 4: x y z w
  bool dimensionLine = false;  // n: the dimension follows the keyword
};

bool parseKeyword(std::string_view token, OffLayout& layout) {
  if (!token.ends_with("OFF")) return false;
  std::string_view prefix = token.substr(0, token.size() - 3);
  while (!prefix.empty()) {
    bool* flag = nullptr;
    std::size_t length = 1;
    if (prefix.starts_with("ST"))
      flag = &layout.texcoords, length = 2;
    else if (prefix[0] == 'C')
      flag = &layout.colors;
    else if (prefix[0] == 'N')
      flag = &layout.normals;
    else if (prefix[0] == '4')
      flag = &layout.homogeneous;
    else if (prefix[0] == 'n')
      flag = &layout.dimensionLine;
    if (flag == nullptr || *flag) return false;
    *flag = true;
    prefix.remove_prefix(length);
  }
  return true;
}

// Keeps per-item text in a vector that stays empty until some item has any, so plain files pay
// nothing for it.
void keepExtra(std::vector<std::string>& extras, std::size_t index, std::string_view text) {
  if (text.empty() && extras.empty()) return;
  if (extras.empty()) extras.resize(index);
  extras.emplace_back(text);
}

// The text from `first` to the end of `last`, both tokens of the same line.
std::string_view spanOfTokens(std::string_view first, std::string_view last) {
  return std::string_view(first.data(), static_cast<std::size_t>(last.data() + last.size() - first.data()));
}

class OffReader {
 public:
  OffReader(const std::filesystem::path& path, std::string_view text)
      : path_(path), text_(text), lines_(text) {}

  Mesh read() {
    readHeader();
    readVertices();
    readFaces();
    return finish();
  }

 private:
  // Moves to the next line with anything but whitespace and comments; false at the end.
  bool nextSignificantLine() {
    while (lines_.next()) {
      splitWhitespace(stripComment(lines_.line()), tokens_);
      if (!tokens_.empty()) return true;
    }
    tokens_.clear();
    return false;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throwReadError(path_, what, lineRef(lines_.lineNumber()));
  }
  [[noreturn]] void fail(const std::string& what, const std::string& item) const {
    throwReadError(path_, what, item + ", " + lineRef(lines_.lineNumber()));
  }

  // Header tokens may be spread over lines ("OFF\n8 6 0" or "OFF 8 6 0").
  std::string_view nextHeaderToken(const char* what) {
    if (headerToken_ >= tokens_.size()) {
      if (!nextSignificantLine()) fail(std::string("file ends before the header's ") + what);
      headerToken_ = 0;
    }
    return tokens_[headerToken_++];
  }

  std::uint64_t headerCount(const char* what) {
    const std::string_view token = nextHeaderToken(what);
    std::uint64_t count = 0;
    if (!parseUnsigned(token, count))
      fail(std::string("the header's ") + what + " " + quoted(token) + " is not a whole number");
    return count;
  }

  void readHeader() {
    if (!nextSignificantLine()) fail("no OFF header: the file holds only comments and blank lines");
    if (parseKeyword(tokens_[0], layout_)) {
      headerToken_ = 1;
      keyword_ = tokens_[0];
    } else if (!looksLikeInteger(tokens_[0])) {
      // The keyword is optional in Geomview's definition; a file starting with its counts is read.
      fail("not an OFF file: it starts with " + quoted(tokens_[0]) +
           " where OFF (or COFF, NOFF, STOFF, ...) belongs");
    }
    if (headerToken_ < tokens_.size() && tokens_[headerToken_] == "BINARY")
      fail("binary OFF is not supported; convert it to ASCII OFF or PLY");
    if (layout_.dimensionLine) {
      const std::uint64_t dimension = headerCount("dimension");
      if (dimension != 3)
        fail("only 3-dimensional OFF is supported, the header gives dimension " + std::to_string(dimension));
    }
    vertexCount_ = headerCount("vertex count");
    faceCount_ = headerCount("face count");
    if (headerToken_ < tokens_.size()) {
      const std::string_view token = tokens_[headerToken_];
      if (!parseUnsigned(token, edgeCount_))
        fail("the header's edge count " + quoted(token) + " is not a whole number");
    }
    if (vertexCount_ > std::numeric_limits<std::uint32_t>::max())
      fail("header declares " + std::to_string(vertexCount_) + " vertices; at most 4294967295 are supported");
  }

  std::size_t bytesLeft() const { return text_.size() - lines_.lineBegin(); }

  float number(std::string_view token, std::size_t vertex) const {
    float value = 0.0f;
    if (!parseFloat(token, value))
      fail(quoted(token) + " is not a number", "vertex " + std::to_string(vertex));
    return value;
  }

  void readVertices() {
    const std::size_t coordinates = layout_.homogeneous ? 4 : 3;
    const std::size_t base = coordinates + (layout_.normals ? 3 : 0);
    const std::size_t texcoordNumbers = layout_.texcoords ? 2 : 0;
    const std::size_t minimum = base + texcoordNumbers + (layout_.colors ? 1 : 0);
    // Counts may lie; the bytes cannot: each number of a vertex line takes at least 2 bytes
    // ("0 0 0\n" is 6).
    const std::size_t plausible = plausibleCount(vertexCount_, bytesLeft(), 2 * minimum);
    positions_.reserve(plausible);
    if (layout_.normals) normals_.reserve(plausible);

    for (std::size_t v = 0; v < vertexCount_; ++v) {
      if (!nextSignificantLine())
        fail("header declares " + std::to_string(vertexCount_) + " vertices but the file ends after " +
             std::to_string(v));
      if (tokens_.size() < minimum)
        fail("vertex " + std::to_string(v) + " has " + std::to_string(tokens_.size()) + " numbers; the " +
             headerName() + " header asks for at least " + std::to_string(minimum));
      glm::vec3 p(number(tokens_[0], v), number(tokens_[1], v), number(tokens_[2], v));
      if (layout_.homogeneous) p /= number(tokens_[3], v);
      positions_.push_back(p);
      if (layout_.normals)
        normals_.emplace_back(number(tokens_[coordinates], v), number(tokens_[coordinates + 1], v),
                              number(tokens_[coordinates + 2], v));
      std::size_t next = base;
      if (layout_.colors) {
        const std::size_t colorNumbers = tokens_.size() - base - texcoordNumbers;
        readColor(std::span(tokens_).subspan(base, colorNumbers), v);
        next += colorNumbers;
      }
      if (layout_.texcoords) {
        // Mesh texture coordinates follow glTF (origin at the top left); OFF's t points up.
        texcoords_.emplace_back(number(tokens_[next], v), 1.0f - number(tokens_[next + 1], v));
      }
      keepExtra(vertexExtras_, v, tokens_.size() > base ? spanOfTokens(tokens_[base], tokens_.back()) : "");
    }
  }

  // A colour is 3 or 4 numbers, integers 0..255 or fractions 0..1, or a single colour-map index
  // (kept in the file text, not decoded: sdm has no colour map).
  void readColor(std::span<const std::string_view> numbers, std::size_t v) {
    if (numbers.size() == 1) {
      (void)number(numbers[0], v);
      colorMapUsed_ = true;
      return;
    }
    if (numbers.size() != 3 && numbers.size() != 4)
      fail("vertex " + std::to_string(v) + " has a colour of " + std::to_string(numbers.size()) +
           " numbers; expected 3 or 4");
    bool bytes = true;
    for (std::string_view n : numbers) bytes = bytes && looksLikeInteger(n);
    const float scale = bytes ? 1.0f / 255.0f : 1.0f;
    glm::vec4 color(1.0f);
    for (std::size_t c = 0; c < numbers.size(); ++c)
      color[static_cast<int>(c)] = number(numbers[c], v) * scale;
    colors_.emplace_back(srgbToLinear(color.x), srgbToLinear(color.y), srgbToLinear(color.z), color.w);
  }

  void readFaces() {
    // A face line takes at least 8 bytes ("3 0 1 2\n").
    const std::size_t plausible = plausibleCount(faceCount_, bytesLeft(), 8);
    triangles_.reserve(plausible);
    polygons_.offsets.reserve(plausible + 1);
    polygons_.indices.reserve(plausible * 3);
    std::vector<std::uint32_t> corners, scratch;
    for (std::size_t f = 0; f < faceCount_; ++f) {
      if (!nextSignificantLine())
        fail("header declares " + std::to_string(faceCount_) + " faces but the file ends after " +
             std::to_string(f));
      auto face = [f] { return "face " + std::to_string(f); };  // only built for a message
      std::uint64_t size = 0;
      if (!parseUnsigned(tokens_[0], size)) fail(quoted(tokens_[0]) + " is not a vertex count", face());
      if (size < 3) fail(face() + " has " + std::to_string(size) + " vertices; a face needs at least 3");
      if (tokens_.size() - 1 < size)
        fail(face() + " lists " + std::to_string(tokens_.size() - 1) + " of its " + std::to_string(size) +
             " vertices");
      corners.clear();
      for (std::size_t c = 1; c <= size; ++c) {
        std::uint64_t index = 0;
        if (!parseUnsigned(tokens_[c], index)) fail(quoted(tokens_[c]) + " is not a vertex index", face());
        if (index >= vertexCount_)
          fail(face() + " uses vertex " + std::to_string(index) + " but the file has " +
               std::to_string(vertexCount_) + " vertices");
        corners.push_back(static_cast<std::uint32_t>(index));
      }
      if (const auto vertex = revisitedVertex(corners, scratch))
        fail(face() + " comes back to vertex " + std::to_string(*vertex) +
             " after leaving it; a polygon's corners must be distinct");
      polygons_.add(corners);
      appendPolygonTriangles(corners, positions_, triangles_);
      keepExtra(faceExtras_, f,
                tokens_.size() > size + 1 ? spanOfTokens(tokens_[size + 1], tokens_.back()) : "");
    }
  }

  Mesh finish() {
    Mesh mesh;
    mesh.positions = std::move(positions_);
    mesh.triangles = std::move(triangles_);
    if (layout_.normals) mesh.normals = std::move(normals_);
    if (layout_.colors && !colorMapUsed_ && colors_.size() == mesh.vertexCount() && !colors_.empty())
      mesh.colors.push_back(std::move(colors_));
    if (layout_.texcoords && !texcoords_.empty()) mesh.texcoords.push_back(std::move(texcoords_));

    auto document = std::make_shared<OffDocument>();
    document->hasColors = layout_.colors;
    document->hasTexcoords = layout_.texcoords;
    document->vertexCount = mesh.vertexCount();
    document->edgeCount = edgeCount_;
    document->polygons = std::move(polygons_);
    document->vertexExtras = std::move(vertexExtras_);
    document->faceExtras = std::move(faceExtras_);
    if (!document->vertexExtras.empty()) document->vertexExtras.resize(document->vertexCount);
    if (!document->faceExtras.empty()) document->faceExtras.resize(document->polygons.size());
    mesh.source = std::move(document);
    return mesh;
  }

  std::string headerName() const { return keyword_.empty() ? "OFF" : std::string(keyword_); }

  const std::filesystem::path& path_;
  std::string_view text_;
  LineScanner lines_;
  std::vector<std::string_view> tokens_;
  std::size_t headerToken_ = 0;
  std::string_view keyword_;
  OffLayout layout_;
  std::uint64_t vertexCount_ = 0, faceCount_ = 0, edgeCount_ = 0;

  std::vector<glm::vec3> positions_, normals_;
  std::vector<glm::vec4> colors_;
  std::vector<glm::vec2> texcoords_;
  bool colorMapUsed_ = false;
  std::vector<glm::uvec3> triangles_;
  PolygonList polygons_;
  std::vector<std::string> vertexExtras_, faceExtras_;
};

void appendVec3(std::string& text, const glm::vec3& v) {
  appendFloat(text, v.x);
  text += ' ';
  appendFloat(text, v.y);
  text += ' ';
  appendFloat(text, v.z);
}

void appendCounts(std::string& text, std::size_t vertices, std::size_t faces, std::uint64_t edges) {
  appendUnsigned(text, vertices);
  text += ' ';
  appendUnsigned(text, faces);
  text += ' ';
  appendUnsigned(text, edges);
  text += '\n';
}

// Gives back the source file's polygons, colours, texture coordinates and face colours around the
// mesh's new positions (and normals, when the mesh has them).
void writeFromDocument(const Mesh& mesh, const OffDocument& document, OutputBuffer& buffer) {
  const bool normals = mesh.normals.size() == mesh.vertexCount();
  std::string& text = buffer.text();
  text += document.hasTexcoords ? "ST" : "";
  text += document.hasColors ? "C" : "";
  text += normals ? "NOFF\n" : "OFF\n";
  appendCounts(text, mesh.vertexCount(), document.polygons.size(), document.edgeCount);
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    appendVec3(text, mesh.positions[v]);
    if (normals) {
      text += ' ';
      appendVec3(text, mesh.normals[v]);
    }
    if (!document.vertexExtras.empty() && !document.vertexExtras[v].empty()) {
      text += ' ';
      text += document.vertexExtras[v];
    }
    text += '\n';
    buffer.flushIfLarge();
  }
  for (std::size_t f = 0; f < document.polygons.size(); ++f) {
    const auto polygon = document.polygons.polygon(f);
    appendUnsigned(text, polygon.size());
    for (std::uint32_t index : polygon) {
      text += ' ';
      appendUnsigned(text, index);
    }
    if (!document.faceExtras.empty() && !document.faceExtras[f].empty()) {
      text += ' ';
      text += document.faceExtras[f];
    }
    text += '\n';
    buffer.flushIfLarge();
  }
}

void writeGeneric(const Mesh& mesh, OutputBuffer& buffer) {
  const std::size_t n = mesh.vertexCount();
  const bool normals = mesh.normals.size() == n;
  const bool colors = !mesh.colors.empty() && mesh.colors[0].size() == n;
  const bool texcoords = !mesh.texcoords.empty() && mesh.texcoords[0].size() == n;
  std::string& text = buffer.text();
  text += texcoords ? "ST" : "";
  text += colors ? "C" : "";
  text += normals ? "NOFF\n" : "OFF\n";
  appendCounts(text, n, mesh.faceCount(), 0);
  for (std::size_t v = 0; v < n; ++v) {
    appendVec3(text, mesh.positions[v]);
    if (normals) {
      text += ' ';
      appendVec3(text, mesh.normals[v]);
    }
    if (colors) {
      const glm::vec4& c = mesh.colors[0][v];
      for (float channel : {linearToSrgb(c.x), linearToSrgb(c.y), linearToSrgb(c.z), c.w}) {
        text += ' ';
        appendUnsigned(text, unitToByte(channel));
      }
    }
    if (texcoords) {
      text += ' ';
      appendFloat(text, mesh.texcoords[0][v].x);
      text += ' ';
      appendFloat(text, 1.0f - mesh.texcoords[0][v].y);
    }
    text += '\n';
    buffer.flushIfLarge();
  }
  for (const glm::uvec3& t : mesh.triangles) {
    text += "3 ";
    appendUnsigned(text, t.x);
    text += ' ';
    appendUnsigned(text, t.y);
    text += ' ';
    appendUnsigned(text, t.z);
    text += '\n';
    buffer.flushIfLarge();
  }
}

}  // namespace

Mesh readOff(const std::filesystem::path& path) {
  const std::string bytes = readFileBytes(path);
  return OffReader(path, withoutUtf8Bom(bytes)).read();
}

void writeOff(const Mesh& mesh, std::ostream& out) {
  OutputBuffer buffer(out);
  const auto* document = dynamic_cast<const OffDocument*>(mesh.source.get());
  if (document != nullptr && document->vertexCount == mesh.vertexCount() &&
      isTriangulationOf(mesh.triangles, document->polygons, mesh.positions))
    writeFromDocument(mesh, *document, buffer);
  else
    writeGeneric(mesh, buffer);
  buffer.flush();
}

}  // namespace sdm
