#pragma once
// Writers format into one growing string and hand it to the stream in large pieces: formatting
// numbers with std::to_chars into a buffer is many times faster than `out << value`.
#include <ostream>
#include <string>

namespace sdm {

class OutputBuffer {
 public:
  explicit OutputBuffer(std::ostream& out) : out_(out) { text_.reserve(kFlushSize + 4096); }
  OutputBuffer(const OutputBuffer&) = delete;
  OutputBuffer& operator=(const OutputBuffer&) = delete;

  /// The pending text; append to it, then call flushIfLarge() now and then.
  std::string& text() { return text_; }
  void flushIfLarge() {
    if (text_.size() >= kFlushSize) flush();
  }
  /// Writes what is pending. Call once at the end (a destructor cannot report a failed write).
  void flush() {
    out_.write(text_.data(), static_cast<std::streamsize>(text_.size()));
    text_.clear();
  }

 private:
  static constexpr std::size_t kFlushSize = 1 << 20;
  std::ostream& out_;
  std::string text_;
};

}  // namespace sdm
