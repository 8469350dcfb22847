#pragma once
// Shared helpers for the test binaries: scratch folders, running the `sdm` command, real meshes.
#include <filesystem>
#include <string>
#include <vector>

namespace sdm::test {

/// A fresh, empty folder under build/test-scratch/<name>/<the running test case>, removed and
/// recreated on each call.
std::filesystem::path scratchDir(const std::string& name);

struct CommandResult {
  int exitCode = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

/// Runs a shell command line, capturing stdout and stderr separately.
CommandResult runCommand(const std::string& commandLine);

/// Runs the built `sdm` binary with the given (already shell-quoted where needed) arguments.
CommandResult runSdm(const std::string& arguments);

/// Quotes one argument for the shell.
std::string shellQuote(const std::string& text);

/// A mesh from CGAL's data set, fetched by tools/fetch-assets (e.g. "bunny00" -> .../bunny00.off).
/// Fails the test with a clear message when the cache is missing.
std::filesystem::path cgalMesh(const std::string& name);

/// A file under the repository's assets/ folder.
std::filesystem::path assetPath(const std::string& name);

/// Reads a whole file as bytes.
std::string readFile(const std::filesystem::path& path);
void writeFile(const std::filesystem::path& path, const std::string& bytes);

}  // namespace sdm::test
