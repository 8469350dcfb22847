#include "io/stl_io.h"

#include <algorithm>
#include <limits>

#include "io/byte_order.h"
#include "io/input/file_bytes.h"
#include "io/input/read_error.h"
#include "io/number_text.h"
#include "io/polygon_list.h"
#include "io/text_scanner.h"
#include "mesh/weld.h"

namespace sdm {
namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kBinaryPreamble = kHeaderBytes + 4;  // header and triangle count
constexpr std::size_t kBinaryTriangleBytes = 50;           // normal, 3 corners, attribute word

std::uint64_t declaredTriangles(std::string_view bytes) {
  return bytes.size() >= kBinaryPreamble ? loadValue<std::uint32_t>(bytes.data() + kHeaderBytes, false) : 0;
}

// Binary files often start with "solid" too, so the size decides first: a file of exactly
// 84 + 50 n bytes is binary. Otherwise "solid" followed by text (after a byte-order mark, if
// any) means ASCII.
bool isAscii(std::string_view bytes) {
  if (bytes.size() >= kBinaryPreamble &&
      bytes.size() == kBinaryPreamble + kBinaryTriangleBytes * declaredTriangles(bytes))
    return false;
  const std::string_view start = trimWhitespace(withoutUtf8Bom(bytes).substr(0, 512));
  if (!start.starts_with("solid")) return false;
  return std::none_of(start.begin(), start.end(), [](char c) {
    const unsigned char u = static_cast<unsigned char>(c);
    return u < 0x20 && !isAsciiSpace(c);
  });
}

std::vector<glm::vec3> readBinaryCorners(const std::filesystem::path& path, std::string_view bytes) {
  if (bytes.size() < kBinaryPreamble)
    throwReadError(path, "file is too short for a binary STL (" + std::to_string(bytes.size()) +
                             " bytes; the header alone takes 84) and does not start with 'solid'");
  const std::uint64_t declared = declaredTriangles(bytes);
  const std::uint64_t held = (bytes.size() - kBinaryPreamble) / kBinaryTriangleBytes;
  if (held < declared)
    throwReadError(path, "binary STL declares " + std::to_string(declared) + " triangles but holds " +
                             std::to_string(held));
  // Bytes beyond the declared triangles (some exporters pad) are ignored.
  std::vector<glm::vec3> corners;
  corners.reserve(static_cast<std::size_t>(declared) * 3);
  for (std::size_t t = 0; t < declared; ++t) {
    const char* triangle = bytes.data() + kBinaryPreamble + t * kBinaryTriangleBytes;
    for (int corner = 0; corner < 3; ++corner) {
      const char* at = triangle + 12 + corner * 12;  // after the facet normal
      corners.emplace_back(loadValue<float>(at, false), loadValue<float>(at + 4, false),
                           loadValue<float>(at + 8, false));
    }
  }
  return corners;
}

// solid name / facet normal nx ny nz / outer loop / vertex x y z (3 or more) / endloop /
// endfacet / ... / endsolid name, possibly several solids in one file.
class AsciiStlReader {
 public:
  AsciiStlReader(const std::filesystem::path& path, std::string_view text) : path_(path), tokens_(text) {}

  std::vector<glm::vec3> read() {
    std::string_view token;
    while (tokens_.next(token)) {
      if (token != "solid") fail("expected 'solid', found " + quoted(token));
      tokens_.skipRestOfLine();  // the solid's name
      readSolid();
    }
    if (!solidSeen_) fail("no 'solid' in the file");
    return std::move(corners_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throwReadError(path_, what, lineRef(tokens_.lineNumber()));
  }
  [[noreturn]] void failInFacet(const std::string& what) const {
    throwReadError(path_, what, "facet " + std::to_string(facets_) + ", " + lineRef(tokens_.lineNumber()));
  }

  std::string_view next(const char* expected) {
    std::string_view token;
    if (!tokens_.next(token)) {
      if (inFacet_) failInFacet(std::string("file ends inside a facet, before '") + expected + "'");
      fail(std::string("file ends before '") + expected + "'");
    }
    return token;
  }

  void expect(const char* keyword) {
    const std::string_view token = next(keyword);
    if (token != keyword) failInFacet(std::string("expected '") + keyword + "', found " + quoted(token));
  }

  float number() {
    const std::string_view token = next("a number");
    float value = 0.0f;
    if (!parseFloat(token, value)) failInFacet(quoted(token) + " is not a number");
    return value;
  }

  void readSolid() {
    solidSeen_ = true;
    while (true) {
      const std::string_view token = next("endsolid");
      if (token == "endsolid") {
        tokens_.skipRestOfLine();
        return;
      }
      if (token != "facet") fail("expected 'facet' or 'endsolid', found " + quoted(token));
      readFacet();
    }
  }

  void readFacet() {
    inFacet_ = true;
    expect("normal");
    for (int axis = 0; axis < 3; ++axis) (void)number();  // recomputed from the corners when needed
    expect("outer");
    expect("loop");
    polygon_.clear();
    while (true) {
      const std::string_view token = next("endloop");
      if (token == "endloop") break;
      if (token != "vertex") failInFacet("expected 'vertex' or 'endloop', found " + quoted(token));
      const float x = number(), y = number(), z = number();
      polygon_.emplace_back(x, y, z);
    }
    if (polygon_.size() < 3)
      failInFacet("a facet has " + std::to_string(polygon_.size()) + " vertices; it needs at least 3");
    // Exporters that write polygons: triangulated as every reader triangulates a polygon, and
    // refused as every reader refuses one that comes back to a corner (by position here).
    if (polygon_.size() > 3 && revisitedVertex(weldByPosition(polygon_).toWelded, scratch_))
      failInFacet("the facet comes back to a corner after leaving it; a polygon's corners must be distinct");
    cornerIndices_.resize(polygon_.size());
    for (std::uint32_t i = 0; i < cornerIndices_.size(); ++i) cornerIndices_[i] = i;
    facetTriangles_.clear();
    appendPolygonTriangles(cornerIndices_, polygon_, facetTriangles_);
    for (const glm::uvec3& t : facetTriangles_)
      corners_.insert(corners_.end(), {polygon_[t.x], polygon_[t.y], polygon_[t.z]});
    expect("endfacet");
    inFacet_ = false;
    ++facets_;
  }

  const std::filesystem::path& path_;
  TokenScanner tokens_;
  std::vector<glm::vec3> corners_, polygon_;
  std::vector<std::uint32_t> cornerIndices_, scratch_;
  std::vector<glm::uvec3> facetTriangles_;
  std::size_t facets_ = 0;
  bool inFacet_ = false;
  bool solidSeen_ = false;
};

}  // namespace

Mesh readStl(const std::filesystem::path& path) {
  const std::string bytes = readFileBytes(path);
  const std::vector<glm::vec3> corners =
      isAscii(bytes) ? AsciiStlReader(path, withoutUtf8Bom(bytes)).read() : readBinaryCorners(path, bytes);
  if (corners.size() > std::numeric_limits<std::uint32_t>::max())
    throwReadError(
        path, "file has " + std::to_string(corners.size() / 3) + " triangles; sdm reads at most 1431655765");

  // STL repeats every corner; welding by exact position gives the indexed mesh.
  const Welding welding = weldByPosition(corners);
  Mesh mesh;
  mesh.positions.reserve(welding.weldedCount());
  for (std::uint32_t corner : welding.firstFileVertex) mesh.positions.push_back(corners[corner]);
  mesh.triangles.reserve(corners.size() / 3);
  for (std::size_t c = 0; c + 2 < corners.size(); c += 3)
    mesh.triangles.emplace_back(welding.toWelded[c], welding.toWelded[c + 1], welding.toWelded[c + 2]);
  return mesh;
}

}  // namespace sdm
