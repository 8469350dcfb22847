// A signal that ends sdm while it writes an output - interrupt, terminate, hang-up, quit - leaves
// neither the output nor its hidden temporary behind, and sdm exits with 128 + the signal.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <optional>
#include <thread>

#include "io/atomic_file.h"
#include "support/test_support.h"

using namespace sdm::test;
namespace fs = std::filesystem;

namespace {

const char* signalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    case SIGQUIT: return "SIGQUIT";
  }
  return "?";
}

// The hidden temporary of `output` in its folder, if there is one.
std::optional<fs::path> temporaryOf(const fs::path& output) {
  std::string prefix = ".";  // appended, not "." + string: GCC 12 warns (-Wrestrict) about that
  prefix += output.filename().string() + ".tmp-";
  for (const auto& entry : fs::directory_iterator(output.parent_path()))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) return entry.path();
  return std::nullopt;
}

pid_t spawnSdm(const std::vector<std::string>& arguments, const fs::path& log) {
  std::vector<char*> argv;
  std::string program = SDM_CLI_PATH;
  argv.push_back(program.data());
  std::vector<std::string> copies = arguments;
  for (std::string& a : copies) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(failed == 0);
  return pid;
}

int exitStatusOf(pid_t pid) {
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST_CASE("sdm killed by a signal in the middle of writing leaves no file behind", "[cli][signals]") {
  const auto dir = scratchDir("signals-cli");
  const fs::path output = dir / "big.obj";  // a level-7 sphere as text: long enough to catch it writing
  for (const int signal : sdm::kCleanedUpSignals) {
    DYNAMIC_SECTION(signalName(signal)) {
      // Stop sdm once its temporary exists, check it is still there (the write may have ended in
      // between: then try again), signal it, and let it go on to handle the signal.
      bool caught = false;
      for (int attempt = 0; attempt < 10 && !caught; ++attempt) {
        const pid_t pid = spawnSdm({"primitive", "sphere:L7", "-o", output.string()}, dir / "log.txt");
        bool exited = false;
        for (int poll = 0; poll < 60000 && !temporaryOf(output); ++poll) {
          if (::waitpid(pid, nullptr, WNOHANG) == pid) {
            exited = true;
            break;
          }
          std::this_thread::sleep_for(std::chrono::microseconds(500));
        }
        if (exited) {
          fs::remove(output);
          continue;
        }
        REQUIRE(::kill(pid, SIGSTOP) == 0);
        caught = temporaryOf(output).has_value();
        if (caught) REQUIRE(::kill(pid, signal) == 0);
        REQUIRE(::kill(pid, SIGCONT) == 0);
        const int status = exitStatusOf(pid);
        if (caught) {
          INFO(readFile(dir / "log.txt"));
          CHECK(status == 128 + signal);
        }
        if (!caught) fs::remove(output);
      }
      REQUIRE(caught);
      CHECK_FALSE(temporaryOf(output));
      CHECK_FALSE(fs::exists(output));
    }
  }
}

TEST_CASE("installInterruptCleanup removes an uncommitted temporary on each signal", "[cli][signals]") {
  const auto dir = scratchDir("signals-library");
  const fs::path output = dir / "report.json";
  for (const int signal : sdm::kCleanedUpSignals) {
    DYNAMIC_SECTION(signalName(signal)) {
      const pid_t pid = ::fork();
      REQUIRE(pid >= 0);
      if (pid == 0) {
        // The child: a temporary with content, then the signal, as if it came from outside.
        sdm::installInterruptCleanup();
        sdm::AtomicOutputFile file(output);
        file.stream() << "{\"partial\":" << std::flush;
        ::raise(signal);
        ::_exit(0);  // not reached: the handler exits with 128 + signal
      }
      CHECK(exitStatusOf(pid) == 128 + signal);
      CHECK_FALSE(temporaryOf(output));
      CHECK_FALSE(fs::exists(output));
    }
  }
}
