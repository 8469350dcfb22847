#include "io/file_bytes.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "io/read_error.h"

namespace sdm {

std::string readFileBytes(const std::filesystem::path& path) {
  struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throwReadError(path, std::string("cannot open (") + std::strerror(errno) + ")");

  // Read straight into a buffer of the file's size, then on until end of file: the size is a
  // hint, not a promise (a pipe has none, a growing file has more).
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  std::string bytes(error ? 0 : static_cast<std::size_t>(size), '\0');
  std::size_t filled = std::fread(bytes.data(), 1, bytes.size(), file.get());
  if (filled == bytes.size()) {
    char chunk[1 << 16];
    std::size_t n;
    while ((n = std::fread(chunk, 1, sizeof chunk, file.get())) > 0) bytes.append(chunk, n);
    filled = bytes.size();
  }
  if (std::ferror(file.get()))
    throwReadError(path, std::string("cannot read (") + std::strerror(errno) + ")");
  bytes.resize(filled);
  return bytes;
}

std::size_t plausibleCount(std::uint64_t declared, std::size_t bytesLeft, std::size_t minBytesPerItem) {
  const std::uint64_t fits = bytesLeft / std::max<std::size_t>(minBytesPerItem, 1);
  return static_cast<std::size_t>(std::min(declared, fits));
}

}  // namespace sdm
