#include "io/atomic_file.h"

#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>
#include <mutex>
#include <random>
#include <system_error>

#include "core/errors.h"
#include "io/input/read_error.h"

namespace sdm {
namespace {

// Temporaries still in flight, kept in fixed storage so the signal handler can unlink them
// without allocating. A slot is "live" while its first byte is non-zero.
constexpr std::size_t kMaxInFlight = 64;
constexpr std::size_t kMaxPath = 4096;
std::array<std::array<char, kMaxPath>, kMaxInFlight> g_inFlight{};
std::array<std::atomic<bool>, kMaxInFlight> g_live{};
std::mutex g_registryMutex;

int registerTemporary(const std::filesystem::path& path) {
  const std::string text = path.string();
  if (text.size() + 1 > kMaxPath) return -1;
  std::lock_guard lock(g_registryMutex);
  for (std::size_t i = 0; i < kMaxInFlight; ++i) {
    if (!g_live[i].load()) {
      std::memcpy(g_inFlight[i].data(), text.c_str(), text.size() + 1);
      g_live[i].store(true);
      return static_cast<int>(i);
    }
  }
  return -1;
}

void unregisterTemporary(int slot) {
  if (slot < 0) return;
  std::lock_guard lock(g_registryMutex);
  g_live[static_cast<std::size_t>(slot)].store(false);
}

extern "C" void removeTemporariesAndExit(int signal) {
  for (std::size_t i = 0; i < kMaxInFlight; ++i) {
    if (g_live[i].load()) ::unlink(g_inFlight[i].data());
  }
  ::_exit(128 + signal);
}

std::filesystem::path temporaryBeside(const std::filesystem::path& destination) {
  std::random_device device;
  const auto tag = std::to_string(device() % 1000000u);
  std::string name = ".";  // appended piece by piece: GCC 12 warns (-Wrestrict) about "." + string
  name += destination.filename().string();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + tag;
  return destination.parent_path() / name;
}

// Refuses a destination that exists and is not a regular file (following symbolic links: a link
// to /dev/null is /dev/null).
void refuseSpecialFile(const std::filesystem::path& destination, const std::string& where) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(destination, error);
  if (!std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) return;
  const char* what = std::filesystem::is_directory(status)           ? "a folder"
                     : std::filesystem::is_fifo(status)              ? "a FIFO"
                     : std::filesystem::is_character_file(status)    ? "a device"
                     : std::filesystem::is_block_file(status)        ? "a device"
                     : std::filesystem::is_socket(status)            ? "a socket"
                                                                     : "not a regular file";
  throw InputError(displayPath(destination) + ": is " + std::string(what) + ", and sdm writes only regular files" + where);
}

}  // namespace

void checkOutputDestination(const std::filesystem::path& destination, const std::string& option) {
  const std::string where = option.empty() ? "" : " (" + option + ")";
  refuseSpecialFile(destination, where);
  const std::filesystem::path folder = destination.parent_path().empty() ? "." : destination.parent_path();
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    throw InputError(displayPath(destination) + ": the output folder '" + displayPath(folder) + "' " +
                     (std::filesystem::exists(folder, error) ? "is not a folder" : "does not exist") + where);
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw InputError(displayPath(destination) + ": cannot write in the output folder '" + displayPath(folder) + "'" + where);
}

AtomicOutputFile::AtomicOutputFile(std::filesystem::path destination)
    : destination_(std::move(destination)), temporary_(temporaryBeside(destination_)) {
  checkOutputDestination(destination_);
  slot_ = registerTemporary(temporary_);
}

AtomicOutputFile::~AtomicOutputFile() {
  if (!committed_) {
    if (stream_.is_open()) stream_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
  unregisterTemporary(slot_);
}

std::ofstream& AtomicOutputFile::stream() {
  if (!stream_.is_open()) {
    stream_.open(temporary_, std::ios::binary | std::ios::trunc);
    if (!stream_) throw InputError(displayPath(destination_) + ": cannot create output file");
  }
  return stream_;
}

void AtomicOutputFile::commit() {
  if (stream_.is_open()) {
    stream_.flush();
    const bool good = static_cast<bool>(stream_);
    stream_.close();
    if (!good) throw InputError(displayPath(destination_) + ": write failed (disk full?)");
  }
  if (!std::filesystem::exists(temporary_))
    throw InputError(displayPath(destination_) + ": nothing was written");
  refuseSpecialFile(destination_, "");  // it may have become one while the output was being made
  std::error_code error;
  std::filesystem::rename(temporary_, destination_, error);
  if (error) throw InputError(displayPath(destination_) + ": cannot move output into place: " + error.message());
  committed_ = true;
}

void installInterruptCleanup() {
  struct sigaction action {};
  action.sa_handler = removeTemporariesAndExit;
  sigemptyset(&action.sa_mask);
  // While one of them is being handled the others wait: the temporaries are removed once.
  for (const int signal : kCleanedUpSignals) sigaddset(&action.sa_mask, signal);
  for (const int signal : kCleanedUpSignals) sigaction(signal, &action, nullptr);
}

bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code error;
  if (std::filesystem::equivalent(a, b, error)) return true;  // both exist: hard links too
  const std::filesystem::path canonicalA = std::filesystem::weakly_canonical(std::filesystem::absolute(a, error), error);
  if (error) return a.lexically_normal() == b.lexically_normal();
  const std::filesystem::path canonicalB = std::filesystem::weakly_canonical(std::filesystem::absolute(b, error), error);
  if (error) return a.lexically_normal() == b.lexically_normal();
  return canonicalA == canonicalB;
}

void refuseOverwritingInput(const std::filesystem::path& output, const std::filesystem::path& input) {
  std::error_code error;
  if (std::filesystem::exists(input, error) && sameFile(output, input))
    throw InputError(displayPath(output) + ": output would overwrite the input; choose another -o");
}

}  // namespace sdm
