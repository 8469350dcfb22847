#pragma once
// Output files appear whole or not at all.
//
// AtomicOutputFile writes to a hidden temporary beside the destination; commit() renames it into
// place. If commit() is never reached (an exception, a crash in between, Ctrl-C, a hang-up or a
// kill through installInterruptCleanup()), the temporary is removed and the destination is
// untouched. Only regular files are written: a destination that is a device, a FIFO, a socket
// or a folder is refused (renaming onto /dev/null would replace the device with a file).
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

namespace sdm {

class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::filesystem::path destination);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  /// Path of the temporary file (for libraries that insist on writing by file name).
  const std::filesystem::path& temporaryPath() const { return temporary_; }
  /// Binary stream on the temporary file.
  std::ofstream& stream();
  /// Flushes, closes and renames the temporary onto the destination. Throws InputError on failure,
  /// and when the destination has become something other than a regular file meanwhile.
  void commit();

 private:
  std::filesystem::path destination_;
  std::filesystem::path temporary_;
  std::ofstream stream_;
  bool committed_ = false;
  int slot_ = -1;  // slot in the interrupt-cleanup registry
};

/// The signals installInterruptCleanup() handles: interrupt (Ctrl-C), terminate, hang-up (the
/// terminal closed) and quit (Ctrl-\).
inline constexpr int kCleanedUpSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

/// Installs handlers for kCleanedUpSignals that delete every uncommitted temporary, then exit
/// with 128 + the signal's number.
void installInterruptCleanup();

/// Throws InputError unless `destination` can be written as a regular file: it is one or does
/// not exist, and its folder exists and is writable; `option` (the one that named it, "-o") ends
/// the message. AtomicOutputFile checks this too; a command calls it before any work, so that a
/// fit is not lost to a missing folder at its end.
void checkOutputDestination(const std::filesystem::path& destination, const std::string& option = "");

/// True when the two paths name the same file: the same path once made absolute, with "." and
/// ".." and symbolic links resolved as far as they exist (a.glb and ./a.glb), or the same
/// existing file (hard links).
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

/// Throws InputError if `output` names the same file as `input` (inputs are never overwritten).
void refuseOverwritingInput(const std::filesystem::path& output, const std::filesystem::path& input);

}  // namespace sdm
