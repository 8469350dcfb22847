#include "io/obj_io.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>

#include "io/color_space.h"
#include "io/input/file_bytes.h"
#include "io/input/read_error.h"
#include "io/number_text.h"
#include "io/obj_document.h"
#include "io/output_buffer.h"
#include "io/text_scanner.h"

namespace sdm {
namespace {

// Tracks, per vertex, which texture coordinate (or normal) its corners use, to decide whether the
// file's per-corner data can be per-vertex data in the mesh: only when every corner of a vertex
// names the same value (two indices holding equal values count as one: files repeat vt lines).
template <typename T>
class CornerAttribute {
 public:
  explicit CornerAttribute(const std::vector<T>& values) : values_(values) {}

  void use(std::uint32_t vertex, std::uint32_t attribute, std::size_t vertexCount) {
    if (chosen_.size() < vertexCount) chosen_.resize(vertexCount, kUnused);
    std::uint32_t& chosen = chosen_[vertex];
    if (chosen == kUnused)
      chosen = attribute;
    else if (chosen != attribute && values_[chosen] != values_[attribute])
      inconsistent_ = true;
    used_ = true;
  }
  /// A corner without this attribute: the mesh cannot have it per vertex.
  void missing() { inconsistent_ = true, incomplete_ = true; }

  /// Every corner has the attribute, but some vertex's corners differ: split the vertex.
  bool seams() const { return used_ && inconsistent_ && !incomplete_; }
  bool complete() const { return used_ && !incomplete_; }

  /// One value per vertex (zero for vertices no face uses), or empty.
  std::vector<T> perVertex(std::size_t vertexCount) const {
    if (!used_ || inconsistent_) return {};
    std::vector<T> result(vertexCount, T(0));
    for (std::size_t v = 0; v < chosen_.size(); ++v)
      if (chosen_[v] != kUnused) result[v] = values_[chosen_[v]];
    return result;
  }

 private:
  static constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
  const std::vector<T>& values_;
  std::vector<std::uint32_t> chosen_;
  bool used_ = false, inconsistent_ = false, incomplete_ = false;
};

class ObjReader {
 public:
  ObjReader(const std::filesystem::path& path, std::shared_ptr<ObjDocument> document)
      : path_(path), document_(std::move(document)), text_(document_->text), lines_(text_) {}

  Mesh read() {
    while (lines_.next()) {
      splitWhitespace(stripComment(lines_.line()), tokens_);
      if (tokens_.empty()) continue;
      const std::string_view keyword = tokens_[0];
      if (keyword == "v")
        readPosition();
      else if (keyword == "vt")
        readTexcoord();
      else if (keyword == "vn")
        readNormal();
      else if (keyword == "f")
        readFace();
      // o g s usemtl mtllib l p and anything else stay in the document's text as written.
    }
    return finish();
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throwReadError(path_, what, lineRef(lines_.lineNumber()));
  }

  float number(std::string_view token) const {
    float value = 0.0f;
    if (!parseFloat(token, value)) fail(quoted(token) + " is not a number");
    return value;
  }

  std::size_t offsetOf(std::string_view part) const {
    return static_cast<std::size_t>(part.data() - text_.data());
  }

  ObjDocument::Line currentLine() const {
    return {lines_.lineBegin(), lines_.lineBegin() + lines_.line().size()};
  }

  void readPosition() {
    const std::size_t numbers = tokens_.size() - 1;
    if (numbers < 3) fail("a v line needs x y z, this one has " + std::to_string(numbers) + " numbers");
    for (std::size_t i = 4; i < tokens_.size(); ++i) (void)number(tokens_[i]);
    positions_.emplace_back(number(tokens_[1]), number(tokens_[2]), number(tokens_[3]));
    // "v x y z r g b" is the common vertex-colour extension; x y z w r g b (7) is ambiguous.
    if (numbers == 6)
      colors_.emplace_back(number(tokens_[4]), number(tokens_[5]), number(tokens_[6]), 1.0f);
    else
      allColored_ = false;
    ObjDocument::PositionLine line;
    static_cast<ObjDocument::Line&>(line) = currentLine();
    line.tailBegin = offsetOf(tokens_[3]) + tokens_[3].size();
    document_->positionLines.push_back(line);
  }

  void readTexcoord() {
    if (tokens_.size() < 2) fail("a vt line needs at least one number");
    for (std::size_t i = 3; i < tokens_.size(); ++i) (void)number(tokens_[i]);
    texcoords_.emplace_back(number(tokens_[1]), tokens_.size() > 2 ? number(tokens_[2]) : 0.0f);
  }

  void readNormal() {
    if (tokens_.size() < 4)
      fail("a vn line needs x y z, this one has " + std::to_string(tokens_.size() - 1) + " numbers");
    normals_.emplace_back(number(tokens_[1]), number(tokens_[2]), number(tokens_[3]));
    document_->normalLines.push_back(currentLine());
  }

  // An OBJ index: 1-based, or negative for "counting back from the last one defined so far".
  std::uint32_t resolve(std::string_view token, std::size_t defined, const char* what,
                        std::string_view corner) const {
    std::int64_t index = 0;
    auto face = [&] { return "face " + std::to_string(document_->polygons.size()); };  // only for a message
    if (!parseSigned(token, index))
      fail(quoted(token) + " is not an index in " + face() + "'s corner " + quoted(corner));
    if (index == 0) fail(face() + " uses index 0 in corner " + quoted(corner) + "; OBJ indices start at 1");
    const std::int64_t resolved = index > 0 ? index - 1 : static_cast<std::int64_t>(defined) + index;
    if (resolved < 0 || resolved >= static_cast<std::int64_t>(defined))
      fail(face() + " uses " + what + " " + std::string(token) + " but only " + std::to_string(defined) +
           " are defined before it");
    return static_cast<std::uint32_t>(resolved);
  }

  void readFace() {
    const std::size_t size = tokens_.size() - 1;
    if (size < 3)
      fail("face " + std::to_string(document_->polygons.size()) + " has " + std::to_string(size) +
           " vertices; a face needs at least 3");
    corners_.clear();
    for (std::size_t c = 1; c < tokens_.size(); ++c) {
      const std::string_view corner = tokens_[c];
      // v, v/vt, v//vn or v/vt/vn
      const std::size_t slash1 = corner.find('/');
      const std::size_t slash2 = slash1 == std::string_view::npos ? slash1 : corner.find('/', slash1 + 1);
      const std::string_view v = corner.substr(0, slash1);
      const std::string_view vt =
          slash1 == std::string_view::npos ? "" : corner.substr(slash1 + 1, slash2 - slash1 - 1);
      const std::string_view vn = slash2 == std::string_view::npos ? "" : corner.substr(slash2 + 1);
      const std::uint32_t vertex = resolve(v, positions_.size(), "vertex", corner);
      corners_.push_back(vertex);
      if (vt.empty()) {
        texcoordUse_.missing();
        cornerTexcoords_.push_back(kNone);
      } else {
        const std::uint32_t t = resolve(vt, texcoords_.size(), "texture coordinate", corner);
        texcoordUse_.use(vertex, t, positions_.size());
        cornerTexcoords_.push_back(t);
      }
      if (vn.empty()) {
        normalUse_.missing();
        cornerNormals_.push_back(kNone);
      } else {
        const std::uint32_t n = resolve(vn, normals_.size(), "normal", corner);
        normalUse_.use(vertex, n, positions_.size());
        document_->normalUses.emplace_back(n, vertex);
        cornerNormals_.push_back(n);
      }
    }
    if (const auto vertex = revisitedVertex(corners_, scratch_))
      fail("face " + std::to_string(document_->polygons.size()) + " comes back to vertex " +
           std::to_string(std::uint64_t{*vertex} + 1) +
           " after leaving it; a polygon's corners must be distinct");
    document_->polygons.add(corners_);
    appendPolygonTriangles(corners_, positions_, triangles_);
  }

  Mesh finish() {
    if (texcoordUse_.seams() || normalUse_.seams()) return finishSplit();
    auto& uses = document_->normalUses;
    std::sort(uses.begin(), uses.end());
    uses.erase(std::unique(uses.begin(), uses.end()), uses.end());

    Mesh mesh;
    const std::size_t n = positions_.size();
    mesh.normals = normalUse_.perVertex(n);
    std::vector<glm::vec2> texcoords = texcoordUse_.perVertex(n);
    if (!texcoords.empty()) {
      // Mesh texture coordinates follow glTF (origin at the top left); OBJ's v points up.
      for (glm::vec2& t : texcoords) t.y = 1.0f - t.y;
      mesh.texcoords.push_back(std::move(texcoords));
    }
    if (allColored_ && n > 0) {
      for (glm::vec4& c : colors_)
        c = glm::vec4(srgbToLinear(c.x), srgbToLinear(c.y), srgbToLinear(c.z), c.w);
      mesh.colors.push_back(std::move(colors_));
    }
    mesh.positions = std::move(positions_);
    mesh.triangles = std::move(triangles_);
    mesh.source = std::move(document_);
    return mesh;
  }

  // Texture coordinates or normals that differ between a vertex's corners: one mesh vertex per
  // distinct (vertex, texture coordinate, normal) corner, so that both come out per vertex. An
  // attribute that some corners lack stays out, as it does without seams.
  Mesh finishSplit() {
    const bool withTexcoords = texcoordUse_.complete(), withNormals = normalUse_.complete();
    ObjDocument::Split& split = document_->split;
    split.firstMeshVertex.assign(positions_.size(), kNone);
    std::unordered_map<CornerKey, std::uint32_t, CornerKeyHash> vertexOf;
    const std::vector<std::uint32_t>& fileCorners = document_->polygons.indices;
    std::vector<std::uint32_t> meshCorners(fileCorners.size());
    Mesh mesh;
    for (std::size_t c = 0; c < fileCorners.size(); ++c) {
      const std::uint32_t v = fileCorners[c];
      CornerKey key{v, withTexcoords ? texcoords_[cornerTexcoords_[c]] : glm::vec2(0.0f),
                    withNormals ? normals_[cornerNormals_[c]] : glm::vec3(0.0f)};
      const auto [it, added] = vertexOf.try_emplace(key, std::uint32_t(split.fileVertex.size()));
      if (added) {
        split.fileVertex.push_back(v);
        if (split.firstMeshVertex[v] == kNone) split.firstMeshVertex[v] = it->second;
      }
      meshCorners[c] = it->second;
    }
    // Vertices no face uses keep a mesh vertex of their own, at the end.
    for (std::uint32_t v = 0; v < positions_.size(); ++v)
      if (split.firstMeshVertex[v] == kNone) split.firstMeshVertex[v] = std::uint32_t(split.fileVertex.size()), split.fileVertex.push_back(v);
    const std::size_t n = split.fileVertex.size();
    mesh.positions.resize(n);
    for (std::size_t i = 0; i < n; ++i) mesh.positions[i] = positions_[split.fileVertex[i]];
    if (withTexcoords || withNormals) {
      std::vector<glm::vec2> texcoords(withTexcoords ? n : 0, glm::vec2(0.0f));
      std::vector<glm::vec3> normals(withNormals ? n : 0, glm::vec3(0.0f, 0.0f, 1.0f));
      for (std::size_t c = 0; c < fileCorners.size(); ++c) {
        if (withTexcoords) texcoords[meshCorners[c]] = texcoords_[cornerTexcoords_[c]];
        if (withNormals) normals[meshCorners[c]] = normals_[cornerNormals_[c]];
      }
      if (withTexcoords) {
        for (glm::vec2& t : texcoords) t.y = 1.0f - t.y;  // glTF's origin at the top left
        mesh.texcoords.push_back(std::move(texcoords));
      }
      mesh.normals = std::move(normals);
    }
    if (allColored_ && !positions_.empty()) {
      std::vector<glm::vec4> colors(n);
      for (std::size_t i = 0; i < n; ++i) {
        const glm::vec4 c = colors_[split.fileVertex[i]];
        colors[i] = glm::vec4(srgbToLinear(c.x), srgbToLinear(c.y), srgbToLinear(c.z), c.w);
      }
      mesh.colors.push_back(std::move(colors));
    }
    const PolygonList& polygons = document_->polygons;
    for (std::size_t f = 0; f < polygons.size(); ++f)
      split.polygons.add(std::span(meshCorners).subspan(polygons.offsets[f], polygons.offsets[f + 1] - polygons.offsets[f]));
    appendPolygonTriangles(split.polygons, mesh.positions, mesh.triangles);
    // Which mesh vertices' new normals each `vn` line gets.
    auto& uses = document_->normalUses;
    uses.clear();
    for (std::size_t c = 0; c < fileCorners.size(); ++c)
      if (cornerNormals_[c] != kNone) uses.emplace_back(cornerNormals_[c], meshCorners[c]);
    std::sort(uses.begin(), uses.end());
    uses.erase(std::unique(uses.begin(), uses.end()), uses.end());
    mesh.source = std::move(document_);
    return mesh;
  }

  struct CornerKey {
    std::uint32_t vertex;
    glm::vec2 texcoord;
    glm::vec3 normal;
    bool operator==(const CornerKey&) const = default;
  };
  struct CornerKeyHash {
    std::size_t operator()(const CornerKey& k) const {
      std::size_t h = std::hash<std::uint32_t>()(k.vertex);
      for (float f : {k.texcoord.x, k.texcoord.y, k.normal.x, k.normal.y, k.normal.z})
        h = h * 1000003u ^ std::hash<float>()(f);
      return h;
    }
  };
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  const std::filesystem::path& path_;
  std::shared_ptr<ObjDocument> document_;
  std::string_view text_;
  LineScanner lines_;
  std::vector<std::string_view> tokens_;
  std::vector<std::uint32_t> corners_, scratch_;

  std::vector<glm::vec3> positions_, normals_;
  std::vector<glm::vec2> texcoords_;
  std::vector<glm::vec4> colors_;
  bool allColored_ = true;
  std::vector<glm::uvec3> triangles_;
  CornerAttribute<glm::vec2> texcoordUse_{texcoords_};
  CornerAttribute<glm::vec3> normalUse_{normals_};
  std::vector<std::uint32_t> cornerTexcoords_, cornerNormals_;  // per corner in file order, or kNone
};

void appendVec3(std::string& text, const char* keyword, const glm::vec3& v) {
  text += keyword;
  for (int axis = 0; axis < 3; ++axis) {
    text += ' ';
    appendFloat(text, v[axis]);
  }
}

// Area-weighted vertex normals, for meshes that come without normals but must fill `vn` lines.
std::vector<glm::vec3> computeVertexNormals(const Mesh& mesh) {
  std::vector<glm::vec3> normals(mesh.vertexCount(), glm::vec3(0.0f));
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 n =
        glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]);
    for (int corner = 0; corner < 3; ++corner) normals[t[corner]] += n;
  }
  for (glm::vec3& n : normals) {
    const float length = glm::length(n);
    n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return normals;
}

// The new value of every `vn` line: the normal of the one vertex whose corners use it, or the
// normalized average when several vertices share it. Unused `vn` lines keep their text.
std::vector<std::optional<glm::vec3>> newNormalLines(const Mesh& mesh, const ObjDocument& document) {
  std::vector<std::optional<glm::vec3>> result(document.normalLines.size());
  if (document.normalUses.empty()) return result;
  std::vector<glm::vec3> computed;
  if (mesh.normals.size() != mesh.vertexCount()) computed = computeVertexNormals(mesh);
  const std::vector<glm::vec3>& vertexNormals = computed.empty() ? mesh.normals : computed;
  const auto& uses = document.normalUses;
  for (std::size_t begin = 0, end = 0; begin < uses.size(); begin = end) {
    const std::uint32_t line = uses[begin].first;
    glm::vec3 sum(0.0f);
    for (end = begin; end < uses.size() && uses[end].first == line; ++end)
      sum += vertexNormals[uses[end].second];
    if (end - begin == 1)
      result[line] = vertexNormals[uses[begin].second];
    else
      result[line] = glm::length(sum) > 0.0f ? glm::normalize(sum) : vertexNormals[uses[begin].second];
  }
  return result;
}

void writeFromDocument(const Mesh& mesh, const ObjDocument& document, OutputBuffer& buffer) {
  const std::vector<std::optional<glm::vec3>> normals = newNormalLines(mesh, document);
  const std::string_view source = document.text;
  std::string& text = buffer.text();
  std::size_t cursor = 0;  // everything before it has been written
  std::size_t v = 0, vn = 0;
  while (v < document.positionLines.size() || vn < document.normalLines.size()) {
    const bool position = vn >= document.normalLines.size() ||
                          (v < document.positionLines.size() &&
                           document.positionLines[v].begin < document.normalLines[vn].begin);
    if (position) {
      const ObjDocument::PositionLine& line = document.positionLines[v];
      text.append(source.substr(cursor, line.begin - cursor));
      appendVec3(text, "v", mesh.positions[document.isSplit() ? document.split.firstMeshVertex[v] : v]);
      text.append(source.substr(line.tailBegin, line.end - line.tailBegin));  // w, colour, comment
      cursor = line.end;
      ++v;
    } else {
      const ObjDocument::Line& line = document.normalLines[vn];
      text.append(source.substr(cursor, line.begin - cursor));
      if (normals[vn])
        appendVec3(text, "vn", *normals[vn]);
      else
        text.append(source.substr(line.begin, line.end - line.begin));
      cursor = line.end;
      ++vn;
    }
    buffer.flushIfLarge();
  }
  text.append(source.substr(cursor));
}

void writeGeneric(const Mesh& mesh, OutputBuffer& buffer) {
  const std::size_t n = mesh.vertexCount();
  const bool normals = mesh.normals.size() == n;
  const bool texcoords = !mesh.texcoords.empty() && mesh.texcoords[0].size() == n;
  const bool colors = !mesh.colors.empty() && mesh.colors[0].size() == n;
  std::string& text = buffer.text();
  text += "# written by sdm\n";
  for (std::size_t v = 0; v < n; ++v) {
    appendVec3(text, "v", mesh.positions[v]);
    if (colors) {
      const glm::vec4& c = mesh.colors[0][v];
      for (float channel : {linearToSrgb(c.x), linearToSrgb(c.y), linearToSrgb(c.z)}) {
        text += ' ';
        appendFloat(text, channel);
      }
    }
    text += '\n';
    buffer.flushIfLarge();
  }
  for (std::size_t v = 0; texcoords && v < n; ++v) {
    text += "vt ";
    appendFloat(text, mesh.texcoords[0][v].x);
    text += ' ';
    appendFloat(text, 1.0f - mesh.texcoords[0][v].y);  // back to OBJ's upward v
    text += '\n';
    buffer.flushIfLarge();
  }
  for (std::size_t v = 0; normals && v < n; ++v) {
    appendVec3(text, "vn", mesh.normals[v]);
    text += '\n';
    buffer.flushIfLarge();
  }
  for (const glm::uvec3& t : mesh.triangles) {
    text += 'f';
    for (int corner = 0; corner < 3; ++corner) {
      const std::uint64_t index = std::uint64_t{t[corner]} + 1;
      text += ' ';
      appendUnsigned(text, index);
      if (texcoords || normals) text += '/';
      if (texcoords) appendUnsigned(text, index);
      if (normals) {
        text += '/';
        appendUnsigned(text, index);
      }
    }
    text += '\n';
    buffer.flushIfLarge();
  }
}

}  // namespace

Mesh readObj(const std::filesystem::path& path) {
  auto document = std::make_shared<ObjDocument>();
  document->text = readFileBytes(path);
  // The document keeps the text without a byte-order mark: every offset into it refers to the
  // text the reader parsed, and the file is written back without one.
  document->text.erase(0, document->text.size() - withoutUtf8Bom(document->text).size());
  return ObjReader(path, std::move(document)).read();
}

std::uint32_t meshVertexOfFileVertex(const Mesh& mesh, std::uint32_t fileVertex) {
  const auto* document = dynamic_cast<const ObjDocument*>(mesh.source.get());
  return document && document->isSplit() ? document->split.firstMeshVertex[fileVertex] : fileVertex;
}

std::size_t fileVertexCount(const Mesh& mesh) {
  const auto* document = dynamic_cast<const ObjDocument*>(mesh.source.get());
  return document && document->isSplit() ? document->split.firstMeshVertex.size() : mesh.vertexCount();
}

void writeObj(const Mesh& mesh, std::ostream& out) {
  OutputBuffer buffer(out);
  const auto* document = dynamic_cast<const ObjDocument*>(mesh.source.get());
  const bool same = document != nullptr && (document->isSplit()
                                                ? document->split.fileVertex.size() == mesh.vertexCount() &&
                                                      isTriangulationOf(mesh.triangles, document->split.polygons, mesh.positions)
                                                : document->positionLines.size() == mesh.vertexCount() &&
                                                      isTriangulationOf(mesh.triangles, document->polygons, mesh.positions));
  if (same)
    writeFromDocument(mesh, *document, buffer);
  else
    writeGeneric(mesh, buffer);
  buffer.flush();
}

}  // namespace sdm
