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
  auto name = "." + destination.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" + tag;
  return destination.parent_path() / name;
}

}  // namespace

AtomicOutputFile::AtomicOutputFile(std::filesystem::path destination)
    : destination_(std::move(destination)), temporary_(temporaryBeside(destination_)) {
  if (!destination_.parent_path().empty() && !std::filesystem::is_directory(destination_.parent_path()))
    throw InputError(destination_.string() + ": output folder does not exist");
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
    if (!stream_) throw InputError(destination_.string() + ": cannot create output file");
  }
  return stream_;
}

void AtomicOutputFile::commit() {
  if (stream_.is_open()) {
    stream_.flush();
    const bool good = static_cast<bool>(stream_);
    stream_.close();
    if (!good) throw InputError(destination_.string() + ": write failed (disk full?)");
  }
  if (!std::filesystem::exists(temporary_))
    throw InputError(destination_.string() + ": nothing was written");
  std::error_code error;
  std::filesystem::rename(temporary_, destination_, error);
  if (error) throw InputError(destination_.string() + ": cannot move output into place: " + error.message());
  committed_ = true;
}

void installInterruptCleanup() {
  struct sigaction action {};
  action.sa_handler = removeTemporariesAndExit;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

void refuseOverwritingInput(const std::filesystem::path& output, const std::filesystem::path& input) {
  std::error_code error;
  const bool same = std::filesystem::exists(output, error) && std::filesystem::equivalent(output, input, error);
  if (same) throw InputError(output.string() + ": output would overwrite the input; choose another -o");
}

}  // namespace sdm
