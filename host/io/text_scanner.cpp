#include "io/text_scanner.h"

#include <algorithm>

namespace sdm {

LineScanner::LineScanner(std::string_view text, std::size_t firstLine)
    : text_(text), line_(text.substr(0, 0)), lineNumber_(firstLine - 1) {}

bool LineScanner::next() {
  if (position_ >= text_.size()) {
    if (!started_) lineNumber_ = std::max<std::size_t>(lineNumber_, 1);
    return false;
  }
  started_ = true;
  const std::size_t newline = text_.find('\n', position_);
  const std::size_t end = newline == std::string_view::npos ? text_.size() : newline;
  line_ = text_.substr(position_, end - position_);
  if (!line_.empty() && line_.back() == '\r') line_.remove_suffix(1);
  position_ = newline == std::string_view::npos ? text_.size() : newline + 1;
  ++lineNumber_;
  return true;
}

TokenScanner::TokenScanner(std::string_view text, std::size_t firstLine)
    : text_(text), lineNumber_(firstLine), firstLine_(firstLine) {}

bool TokenScanner::next(std::string_view& token) {
  if (ended_) return false;
  while (position_ < text_.size() && isAsciiSpace(text_[position_])) {
    if (text_[position_] == '\n') ++lineNumber_;
    ++position_;
  }
  if (position_ >= text_.size()) {
    // A final line break ends the last line; it does not start a new one.
    if (!text_.empty() && text_.back() == '\n' && lineNumber_ > firstLine_) --lineNumber_;
    ended_ = true;
    return false;
  }
  const std::size_t begin = position_;
  while (position_ < text_.size() && !isAsciiSpace(text_[position_])) ++position_;
  token = text_.substr(begin, position_ - begin);
  return true;
}

void TokenScanner::skipRestOfLine() {
  while (position_ < text_.size() && text_[position_] != '\n') ++position_;
}

void splitWhitespace(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && isAsciiSpace(line[i])) ++i;
    if (i >= line.size()) return;
    const std::size_t begin = i;
    while (i < line.size() && !isAsciiSpace(line[i])) ++i;
    tokens.push_back(line.substr(begin, i - begin));
  }
}

std::string_view stripComment(std::string_view line, char marker) {
  const std::size_t at = line.find(marker);
  return at == std::string_view::npos ? line : line.substr(0, at);
}

std::string_view trimWhitespace(std::string_view text) {
  while (!text.empty() && isAsciiSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && isAsciiSpace(text.back())) text.remove_suffix(1);
  return text;
}

}  // namespace sdm
