#include "io/input/file_bytes.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "io/input/read_error.h"

namespace sdm {
namespace {

// Closes the descriptor however the read ends.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string errnoText() {
  return std::strerror(errno);
}

}  // namespace

std::string readFileBytes(const std::filesystem::path& path) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer; the fstat below
  // refuses it (and any device or socket) before anything is read. It changes nothing for a
  // regular file.
  FileDescriptor file(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (file.get() < 0) throwReadError(path, "cannot open (" + errnoText() + ")");
  struct stat status {};
  if (::fstat(file.get(), &status) != 0) throwReadError(path, "cannot read (" + errnoText() + ")");
  if (S_ISDIR(status.st_mode)) throwReadError(path, "is a folder, not a file");
  if (!S_ISREG(status.st_mode))
    throwReadError(path, "is not a regular file (a device, FIFO or socket); sdm reads only regular files");

  // Read into a buffer of the file's size, then on until end of file: the size is a hint, not a
  // promise (a growing file has more, a file in /proc says 0).
  std::string bytes(static_cast<std::size_t>(std::max<off_t>(status.st_size, 0)), '\0');
  const auto readSome = [&](char* into, std::size_t size) {
    while (true) {
      const ssize_t n = ::read(file.get(), into, size);
      if (n >= 0) return static_cast<std::size_t>(n);
      if (errno != EINTR) throwReadError(path, "cannot read (" + errnoText() + ")");
    }
  };
  std::size_t filled = 0;
  while (filled < bytes.size()) {
    const std::size_t n = readSome(bytes.data() + filled, bytes.size() - filled);
    if (n == 0) break;
    filled += n;
  }
  if (filled == bytes.size()) {
    char chunk[1 << 16];
    while (const std::size_t n = readSome(chunk, sizeof chunk)) {
      bytes.append(chunk, n);
      filled = bytes.size();
    }
  }
  bytes.resize(filled);
  return bytes;
}

std::string_view withoutUtf8Bom(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  return text.starts_with(kBom) ? text.substr(kBom.size()) : text;
}

std::size_t plausibleCount(std::uint64_t declared, std::size_t bytesLeft, std::size_t minBytesPerItem) {
  const std::uint64_t fits = bytesLeft / std::max<std::size_t>(minBytesPerItem, 1);
  return static_cast<std::size_t>(std::min(declared, fits));
}

}  // namespace sdm
