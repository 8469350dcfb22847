#include "support/test_support.h"

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <functional>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace sdm::test {

std::filesystem::path scratchDir(const std::string& name) {
  // One folder per test case as well: ctest runs test cases side by side, each in a process of
  // its own, and two that share a helper (and so a name) must not clear each other's files.
  const std::string testCase = Catch::getResultCapture().getCurrentTestName();
  char folder[16];
  std::snprintf(folder, sizeof folder, "%08zx", std::hash<std::string>{}(testCase) & 0xffffffffu);
  const auto dir = std::filesystem::path(SDM_BINARY_DIR) / "test-scratch" / name / folder;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') quoted += "'\\''";
    else quoted += c;
  }
  return quoted + "'";
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void writeFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

CommandResult runCommand(const std::string& commandLine) {
  const auto errPath = std::filesystem::temp_directory_path() /
                       ("sdm-test-stderr-" + std::to_string(::getpid()) + "-" + std::to_string(std::rand()));
  const std::string full = "(" + commandLine + ") 2>" + shellQuote(errPath.string());
  CommandResult result;
  FILE* pipe = ::popen(full.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.err = readFile(errPath);
  std::filesystem::remove(errPath);
  return result;
}

CommandResult runSdm(const std::string& arguments) { return runCommand(shellQuote(SDM_CLI_PATH) + " " + arguments); }

std::filesystem::path cgalMesh(const std::string& name) {
  const auto path = std::filesystem::path(SDM_SOURCE_DIR) / ".cache" / "cgal" / "meshes" / (name + ".off");
  INFO("CGAL data set missing: run tools/fetch-assets first (looked for " << path << ")");
  REQUIRE(std::filesystem::exists(path));
  return path;
}

std::filesystem::path assetPath(const std::string& name) { return std::filesystem::path(SDM_SOURCE_DIR) / "assets" / name; }

}  // namespace sdm::test
