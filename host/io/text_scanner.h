#pragma once
// Walking a text buffer by lines (OFF, OBJ) or by whitespace-separated tokens (ASCII PLY and STL),
// always knowing the line number, so that every message can say where the problem is.
#include <cstddef>
#include <string_view>
#include <vector>

namespace sdm {

/// Lines of a buffer, numbered from `firstLine`. A line excludes its "\n" and a trailing "\r".
class LineScanner {
 public:
  explicit LineScanner(std::string_view text, std::size_t firstLine = 1);

  /// Moves to the next line; false (and no change) at the end of the text.
  bool next();
  std::string_view line() const { return line_; }
  /// Number of the current line; at the end of the text, the number of the last line.
  std::size_t lineNumber() const { return lineNumber_; }
  /// Offset of the current line's first byte in the text.
  std::size_t lineBegin() const { return static_cast<std::size_t>(line_.data() - text_.data()); }

 private:
  std::string_view text_;
  std::string_view line_;
  std::size_t position_ = 0;
  std::size_t lineNumber_;
  bool started_ = false;
};

/// Whitespace-separated tokens of a buffer, across lines.
class TokenScanner {
 public:
  explicit TokenScanner(std::string_view text, std::size_t firstLine = 1);

  /// The next token; false at the end of the text.
  bool next(std::string_view& token);
  /// Skips the rest of the current line (after a token that takes the whole line, like STL's name).
  void skipRestOfLine();
  /// Line of the last token returned; at the end of the text, the last line.
  std::size_t lineNumber() const { return lineNumber_; }
  /// Bytes after the last token returned.
  std::size_t bytesLeft() const { return text_.size() - position_; }

 private:
  std::string_view text_;
  std::size_t position_ = 0;
  std::size_t lineNumber_;
  std::size_t firstLine_;
  bool ended_ = false;
};

/// Splits a line at spaces, tabs and other ASCII whitespace; `tokens` is cleared first.
void splitWhitespace(std::string_view line, std::vector<std::string_view>& tokens);

/// The line up to (not including) the first `marker`.
std::string_view stripComment(std::string_view line, char marker = '#');

std::string_view trimWhitespace(std::string_view text);

inline bool isAsciiSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

}  // namespace sdm
