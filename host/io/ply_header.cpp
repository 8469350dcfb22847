#include "io/ply_header.h"

#include <vector>

#include "io/input/read_error.h"
#include "io/number_text.h"
#include "io/text_scanner.h"

namespace sdm {
namespace {

PlyType requireType(const std::filesystem::path& path, std::string_view name, std::size_t line) {
  const auto type = plyTypeFromName(name);
  if (!type) throwReadError(path, "unknown property type " + quoted(name), lineRef(line));
  return *type;
}

}  // namespace

PlyBodyStart parsePlyHeader(const std::filesystem::path& path, std::string_view bytes,
                            PlyDocument& document) {
  LineScanner lines(bytes);
  if (!lines.next() || trimWhitespace(lines.line()) != "ply")
    throwReadError(path, "not a PLY file: the first line is not 'ply'", lineRef(1));
  document.headerLines.emplace_back(lines.line());

  bool formatSeen = false;
  std::vector<std::string_view> tokens;
  while (lines.next()) {
    const std::size_t line = lines.lineNumber();
    auto fail = [&](const std::string& what) { throwReadError(path, what, lineRef(line)); };
    document.headerLines.emplace_back(lines.line());
    splitWhitespace(lines.line(), tokens);
    if (tokens.empty()) continue;
    const std::string_view keyword = tokens[0];

    if (keyword == "end_header") {
      if (!formatSeen) fail("the header has no format line");
      const std::size_t newline = bytes.find('\n', lines.lineBegin());
      return {newline == std::string_view::npos ? bytes.size() : newline + 1, line + 1};
    }
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      if (tokens.size() < 2) fail("the format line names no format");
      if (tokens[1] == "ascii")
        document.encoding = PlyEncoding::Ascii;
      else if (tokens[1] == "binary_little_endian")
        document.encoding = PlyEncoding::BinaryLittleEndian;
      else if (tokens[1] == "binary_big_endian")
        document.encoding = PlyEncoding::BinaryBigEndian;
      else
        fail("unknown PLY format " + quoted(tokens[1]) +
             " (expected ascii, binary_little_endian or binary_big_endian)");
      formatSeen = true;
    } else if (keyword == "element") {
      if (tokens.size() != 3) fail("an element line needs a name and a count");
      PlyElement element;
      element.name = tokens[1];
      if (!parseUnsigned(tokens[2], element.count))
        fail("the count of element '" + element.name + "' is " + quoted(tokens[2]) + ", not a whole number");
      element.lastHeaderLine = document.headerLines.size() - 1;
      document.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (document.elements.empty()) fail("a property line comes before any element line");
      PlyProperty property;
      if (tokens.size() >= 2 && tokens[1] == "list") {
        if (tokens.size() != 5) fail("a list property line needs a count type, an item type and a name");
        property.listCountType = requireType(path, tokens[2], line);
        if (!isPlyInteger(*property.listCountType))
          fail("a list's count type must be an integer type, not " + quoted(tokens[2]));
        property.type = requireType(path, tokens[3], line);
        property.name = tokens[4];
      } else {
        if (tokens.size() != 3) fail("a property line needs a type and a name");
        property.type = requireType(path, tokens[1], line);
        property.name = tokens[2];
      }
      PlyElement& element = document.elements.back();
      element.properties.push_back(std::move(property));
      element.lastHeaderLine = document.headerLines.size() - 1;
    } else {
      fail("unknown header line starting with " + quoted(keyword));
    }
  }
  throwReadError(path, "the header has no end_header line", lineRef(lines.lineNumber()));
}

}  // namespace sdm
