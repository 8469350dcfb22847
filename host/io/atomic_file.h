#pragma once
// Output files appear whole or not at all.
//
// AtomicOutputFile writes to a hidden temporary beside the destination; commit() renames it into
// place. If commit() is never reached (an exception, a crash in between, Ctrl-C through
// installInterruptCleanup()), the temporary is removed and the destination is untouched.
#include <filesystem>
#include <fstream>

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
  /// Flushes, closes and renames the temporary onto the destination. Throws InputError on failure.
  void commit();

 private:
  std::filesystem::path destination_;
  std::filesystem::path temporary_;
  std::ofstream stream_;
  bool committed_ = false;
  int slot_ = -1;  // slot in the interrupt-cleanup registry
};

/// Installs SIGINT/SIGTERM handlers that delete every uncommitted temporary, then exit(130).
void installInterruptCleanup();

/// Throws InputError if `output` names the same file as `input` (inputs are never overwritten).
void refuseOverwritingInput(const std::filesystem::path& output, const std::filesystem::path& input);

}  // namespace sdm
