// Output paths are checked before any work: two outputs naming one file, an output naming an
// input, a destination that is not a regular file, a missing output folder. Each is refused with
// one line naming the options, exit 2, and nothing written - not even the outputs that were fine,
// which shows that no fit ran.
#include <sys/stat.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "support/test_support.h"

using namespace sdm::test;
namespace fs = std::filesystem;

namespace {

void expectRefusal(const CommandResult& result, const std::vector<std::string>& phrases) {
  INFO("stderr: " << result.err);
  CHECK(result.exitCode == 2);
  CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
  for (const std::string& phrase : phrases) CHECK_THAT(result.err, Catch::Contains(phrase));
}

// The names in `dir`, so a test can say that a refusal left exactly what was there.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Runs `command` in `dir` (paths relative to it) and checks the refusal left the folder as it was.
void expectRefusedIn(const fs::path& dir, const std::string& command, const std::vector<std::string>& phrases) {
  INFO(command);
  const std::vector<std::string> before = listing(dir);
  expectRefusal(runCommand("cd " + shellQuote(dir.string()) + " && " + shellQuote(SDM_CLI_PATH) + " " + command), phrases);
  CHECK(listing(dir) == before);
}

const char* kOctahedronOff =
    "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
    "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";

}  // namespace

TEST_CASE("two outputs of one command naming the same file are refused before the fit", "[cli][outputs]") {
  const auto dir = scratchDir("outputs-collide");
  fs::create_directory(dir / "sub");
  fs::create_directory_symlink("sub", dir / "linked");  // linked/x is sub/x
  const std::string fit = "fit sphere:L1 sphere:L2 -o out.glb";
  expectRefusedIn(dir, fit + " --report out.glb", {"out.glb: -o and --report name the same file"});
  expectRefusedIn(dir, fit + " --report ./out.glb", {"-o and --report name the same file"});
  expectRefusedIn(dir, fit + " --write-target sub/../out.glb", {"-o and --write-target name the same file"});
  expectRefusedIn(dir, "fit sphere:L1 sphere:L2 -o sub/out.glb --write-target linked/out.glb",
                  {"-o and --write-target name the same file"});
  expectRefusedIn(dir, fit + " --preview p.png --report p.png", {"--report and --preview name the same file"});
  expectRefusedIn(dir, fit + " --write-target t.off --report ../" + dir.filename().string() + "/t.off",
                  {"--report and --write-target name the same file"});
}

TEST_CASE("an output naming an input is refused, whatever the spelling", "[cli][outputs]") {
  const auto dir = scratchDir("outputs-inputs");
  writeFile(dir / "target.off", kOctahedronOff);
  writeFile(dir / "features.json", "[]");
  fs::create_hard_link(dir / "target.off", dir / "hard.off");
  const std::string fit = "fit sphere:L1 target.off -o out.glb";
  expectRefusedIn(dir, "fit sphere:L1 target.off -o ./target.off", {"-o would overwrite the input TARGET"});
  expectRefusedIn(dir, fit + " --report target.off", {"--report would overwrite the input TARGET"});
  expectRefusedIn(dir, fit + " --write-target hard.off", {"--write-target would overwrite the input TARGET"});
  expectRefusedIn(dir, "fit target.off sphere:L2 -o out.glb --write-target ./target.off", {"would overwrite the input TEMPLATE"});
  expectRefusedIn(dir, fit + " --features features.json --report ./features.json", {"would overwrite the input --features"});
  expectRefusedIn(dir, "convert target.off ./target.off", {"OUT would overwrite the input IN"});
  expectRefusedIn(dir, "convert target.off hard.off", {"OUT would overwrite the input IN"});
  CHECK(readFile(dir / "target.off") == kOctahedronOff);
}

TEST_CASE("a destination that is not a regular file is refused, and left as it is", "[cli][outputs]") {
  const auto dir = scratchDir("outputs-special");
  REQUIRE(::mkfifo((dir / "fifo.json").c_str(), 0644) == 0);
  REQUIRE(::mkfifo((dir / "fifo.glb").c_str(), 0644) == 0);
  REQUIRE(::mkfifo((dir / "fifo.png").c_str(), 0644) == 0);
  fs::create_directory(dir / "folder.glb");
  fs::create_symlink("fifo.json", dir / "link.json");  // followed: a link to a FIFO is a FIFO
  const std::string fit = "fit sphere:L1 sphere:L2 -o out.glb";
  expectRefusedIn(dir, fit + " --report fifo.json", {"fifo.json: is a FIFO", "(--report)"});
  expectRefusedIn(dir, fit + " --report link.json", {"link.json: is a FIFO", "(--report)"});
  expectRefusedIn(dir, "fit sphere:L1 sphere:L2 -o fifo.glb", {"is a FIFO", "(-o)"});
  expectRefusedIn(dir, fit + " --preview fifo.png", {"is a FIFO", "(--preview)"});
  expectRefusedIn(dir, fit + " --write-target folder.glb", {"folder.glb: is a folder", "(--write-target)"});
  expectRefusedIn(dir, "primitive sphere -o fifo.glb", {"is a FIFO", "(-o)"});
  expectRefusedIn(dir, "render sphere:L1 -o fifo.png", {"is a FIFO", "(-o)"});
  expectRefusedIn(dir, "convert " + shellQuote(assetPath("cow.off").string()) + " folder.glb", {"is a folder", "(OUT)"});
  CHECK(fs::is_fifo(dir / "fifo.json"));
  CHECK(fs::is_fifo(dir / "fifo.glb"));
  CHECK(fs::is_directory(dir / "folder.glb"));
  CHECK(fs::is_empty(dir / "folder.glb"));
}

TEST_CASE("a missing output folder is refused before the fit, which then writes nothing", "[cli][outputs]") {
  const auto dir = scratchDir("outputs-folder");
  // The other outputs are fine: had the fit run, out.glb would be there.
  const std::string fit = "fit sphere:L1 sphere:L2 -o out.glb";
  expectRefusedIn(dir, "fit sphere:L1 sphere:L2 -o missing/out.glb", {"the output folder 'missing' does not exist (-o)"});
  expectRefusedIn(dir, fit + " --report missing/r.json", {"'missing' does not exist (--report)"});
  expectRefusedIn(dir, fit + " --preview missing/p.png", {"'missing' does not exist (--preview)"});
  expectRefusedIn(dir, fit + " --write-target missing/t.off", {"'missing' does not exist (--write-target)"});
  writeFile(dir / "file", "");
  expectRefusedIn(dir, fit + " --report file/r.json", {"the output folder 'file' is not a folder (--report)"});
  expectRefusedIn(dir, "primitive sphere -o missing/s.off", {"(-o)"});
  expectRefusedIn(dir, "render sphere:L1 -o missing/r.png", {"(-o)"});
  expectRefusedIn(dir, "convert " + shellQuote(assetPath("cow.off").string()) + " missing/c.glb", {"(OUT)"});
  // A name that holds a newline still makes one line: the control character is shown as \n.
  expectRefusedIn(dir, "fit sphere:L1 sphere:L2 -o " + shellQuote("no\nsuch/out.glb"),
                  {"no\\nsuch/out.glb: the output folder 'no\\nsuch' does not exist (-o)"});
  expectRefusedIn(dir, "fit sphere:L1 sphere:L2 -o out.glb --report " + shellQuote("file/r\n.json"),
                  {"file/r\\n.json: the output folder 'file' is not a folder (--report)"});
}
