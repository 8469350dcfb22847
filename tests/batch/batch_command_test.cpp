// `sdm batch` end to end: real fits of a small template onto small targets, read back from the
// written files; a failing item among good ones; resuming after a kill; shards merged.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <signal.h>

#include <chrono>
#include <thread>

#include "io/mesh_io.h"
#include "primitives/primitives.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;
namespace fs = std::filesystem;

namespace {

const char* kTemplate = "sphere:L2";

// Three small closed targets and a manifest naming them, in `dir`.
fs::path writeTargets(const fs::path& dir, bool withBadOne) {
  std::string manifest = "target,name,seed\n";
  for (const char* kind : {"ellipsoid", "box", "capsule"}) {
    REQUIRE(runSdm(std::string("primitive ") + kind + " -o " + shellQuote((dir / (std::string(kind) + ".off")).string())).exitCode == 0);
    manifest += std::string(kind) + ".off,," + (std::string(kind) == "box" ? "5" : "") + "\n";
  }
  if (withBadOne) {
    writeFile(dir / "nan.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    manifest += "nan.off,broken,\n";
  }
  writeFile(dir / "items.csv", manifest);
  return dir / "items.csv";
}

nlohmann::json readJson(const fs::path& path) { return nlohmann::json::parse(readFile(path)); }

CommandResult runBatch(const fs::path& manifest, const fs::path& out, const std::string& extra = "") {
  return runSdm(std::string("batch ") + kTemplate + " --manifest " + shellQuote(manifest.string()) + " -o " +
                shellQuote(out.string()) + " --progress json " + extra);
}

}  // namespace

TEST_CASE("sdm batch fits every item as sdm fit does, whatever --jobs, and records a failing item without stopping", "[batch]") {
  const auto dir = scratchDir("batch-fits");
  const fs::path manifest = writeTargets(dir, true);
  const CommandResult two = runBatch(manifest, dir / "two", "--jobs 2");
  INFO(two.err);
  CHECK(two.exitCode == 3);  // one item failed
  const CommandResult one = runBatch(manifest, dir / "one", "--jobs 1");
  CHECK(one.exitCode == 3);

  const Mesh sphere = makePrimitive(parsePrimitiveSpec(kTemplate));
  for (const char* name : {"ellipsoid", "box", "capsule"}) {
    INFO(name);
    const fs::path fitted = dir / "two" / (std::string(name) + ".glb");
    REQUIRE(fs::exists(fitted));
    CHECK(readFile(fitted) == readFile(dir / "one" / (std::string(name) + ".glb")));
    const Mesh back = readMesh(fitted);
    CHECK(back.triangles == sphere.triangles);  // the template's faces, in order
    const nlohmann::json report = readJson(dir / "two" / (std::string(name) + ".json"));
    CHECK(report["quality"]["flipped_faces"] == 0);
    CHECK(report["quality"]["output_to_target"]["p95_percent"].get<double>() < 2.0);
    CHECK(report["batch"]["key"].get<std::string>().size() == 16);
  }
  // The same bytes as one `sdm fit` with the item's seed (the box has its own, 5).
  const CommandResult single = runSdm(std::string("fit ") + kTemplate + " " + shellQuote((dir / "box.off").string()) + " -o " +
                                      shellQuote((dir / "box-fit.glb").string()) + " --seed 5 --progress none");
  REQUIRE(single.exitCode == 0);
  CHECK(readFile(dir / "box-fit.glb") == readFile(dir / "two" / "box.glb"));

  const nlohmann::json summary = readJson(dir / "two" / "summary.json");
  CHECK(readFile(dir / "two" / "summary.json") == readFile(dir / "one" / "summary.json"));
  CHECK(summary["counts"]["ok"] == 3);
  CHECK(summary["counts"]["failed"] == 1);
  REQUIRE(summary["items"].size() == 4);
  CHECK(summary["items"][1]["output"] == "box.glb");  // relative to the folder: sdm average reads it
  CHECK(summary["items"][3]["status"] == "failed");
  CHECK_THAT(summary["items"][3]["error"].get<std::string>(), Catch::Contains("nan.off") && Catch::Contains("nothing to fit"));
  CHECK(!fs::exists(dir / "two" / "broken.glb"));
  CHECK_THAT(readFile(dir / "two" / "summary.txt"), Catch::Contains("3 of 4 items ok, 1 failed"));
}

TEST_CASE("a rerun keeps finished items and fits again only what changed", "[batch]") {
  const auto dir = scratchDir("batch-resume");
  const fs::path manifest = writeTargets(dir, false);
  REQUIRE(runBatch(manifest, dir / "out").exitCode == 0);
  const std::string ellipsoidBytes = readFile(dir / "out" / "ellipsoid.glb");
  const auto boxWritten = fs::last_write_time(dir / "out" / "box.glb");

  const CommandResult again = runBatch(manifest, dir / "out");
  REQUIRE(again.exitCode == 0);
  CHECK(std::count(again.err.begin(), again.err.end(), '\n') >= 3);
  CHECK_THAT(again.err, Catch::Contains("\"kept\":3"));
  CHECK(fs::last_write_time(dir / "out" / "box.glb") == boxWritten);

  // A changed target is fitted again; the others are kept.
  REQUIRE(runSdm("primitive ellipsoid --radii 1x0.5x0.3 -o " + shellQuote((dir / "ellipsoid.off").string())).exitCode == 0);
  const CommandResult changed = runBatch(manifest, dir / "out");
  REQUIRE(changed.exitCode == 0);
  CHECK_THAT(changed.err, Catch::Contains("\"kept\":2"));
  CHECK(readFile(dir / "out" / "ellipsoid.glb") != ellipsoidBytes);
  CHECK(fs::last_write_time(dir / "out" / "box.glb") == boxWritten);
  // Another option is another fit.
  const CommandResult reseeded = runBatch(manifest, dir / "out", "--seed 9");
  CHECK_THAT(reseeded.err, Catch::Contains("\"kept\":1"));  // the box keeps its own seed
}

TEST_CASE("after a kill -9 in the middle, a rerun finishes the rest and gives the bytes of an uninterrupted run", "[batch][slow]") {
  const auto dir = scratchDir("batch-kill");
  const fs::path manifest = writeTargets(dir, false);
  REQUIRE(runBatch(manifest, dir / "whole", "--jobs 1").exitCode == 0);
  const fs::path out = dir / "killed";
  fs::create_directories(out);
  const std::string line = std::string(SDM_CLI_PATH) + " batch " + kTemplate + " --manifest " + shellQuote(manifest.string()) +
                           " -o " + shellQuote(out.string()) + " --jobs 1 --progress none >/dev/null 2>&1 & echo $!";
  const CommandResult started = runCommand(line);
  const pid_t pid = pid_t(std::stol(started.out));
  // Killed once the first item's report is there and before the last's.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out / "ellipsoid.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  REQUIRE(fs::exists(out / "ellipsoid.json"));
  const bool allDone = fs::exists(out / "capsule.json");
  const auto firstWritten = fs::last_write_time(out / "ellipsoid.glb");

  const CommandResult rerun = runBatch(manifest, out, "--jobs 1");
  REQUIRE(rerun.exitCode == 0);
  if (!allDone) CHECK_THAT(rerun.err, !Catch::Contains("\"kept\":3"));
  CHECK(fs::last_write_time(out / "ellipsoid.glb") == firstWritten);  // not fitted again
  for (const char* name : {"ellipsoid", "box", "capsule"})
    CHECK(readFile(out / (std::string(name) + ".glb")) == readFile(dir / "whole" / (std::string(name) + ".glb")));
  CHECK(readFile(out / "summary.json") == readFile(dir / "whole" / "summary.json"));
  for (const fs::directory_entry& entry : fs::directory_iterator(out))
    CHECK(entry.path().filename().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("shards from flags or from Slurm's variables merge into the summary of one run", "[batch]") {
  const auto dir = scratchDir("batch-shards");
  const fs::path manifest = writeTargets(dir, true);
  REQUIRE(runBatch(manifest, dir / "whole").exitCode == 3);
  const fs::path shards = dir / "shards";
  CHECK(runBatch(manifest, shards, "--shard-index 0 --shard-count 3").exitCode == 3);  // items 0 and 3 (the broken one)
  // Nothing merged while a shard is missing.
  const CommandResult early = runSdm("batch --summarize " + shellQuote(shards.string()));
  CHECK(early.exitCode == 3);
  CHECK_THAT(early.err, Catch::Contains("shards 1, 2 have not written"));
  CHECK(!fs::exists(shards / "summary.json"));
  for (const char* task : {"11", "12"}) {
    const CommandResult shard = runCommand("SLURM_ARRAY_TASK_ID=" + std::string(task) + " SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_COUNT=3 " +
                                           std::string(SDM_CLI_PATH) + " batch " + kTemplate + " --manifest " +
                                           shellQuote(manifest.string()) + " -o " + shellQuote(shards.string()) + " --progress none");
    CHECK(shard.exitCode == 0);
  }
  CHECK(fs::exists(shards / "summary.shard-1-of-3.json"));
  const CommandResult merged = runSdm("batch --summarize " + shellQuote(shards.string()));
  CHECK(merged.exitCode == 3);  // the broken item failed
  CHECK(readFile(shards / "summary.json") == readFile(dir / "whole" / "summary.json"));
  for (const char* name : {"ellipsoid", "box", "capsule"})
    CHECK(readFile(shards / (std::string(name) + ".glb")) == readFile(dir / "whole" / (std::string(name) + ".glb")));
}

TEST_CASE("sdm batch refuses bad arguments in one line with exit 2 and stops items past their time", "[batch]") {
  const auto dir = scratchDir("batch-refusals");
  const fs::path manifest = writeTargets(dir, false);
  const auto refused = [&](const std::string& arguments, const std::string& phrase) {
    const CommandResult result = runSdm(arguments);
    INFO(arguments << "\n" << result.err);
    CHECK(result.exitCode == 2);
    CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
    CHECK_THAT(result.err, Catch::Contains(phrase));
  };
  const std::string m = shellQuote(manifest.string()), out = shellQuote((dir / "out").string());
  refused(std::string("batch ") + kTemplate + " " + shellQuote((dir / "box.off").string()) + " --manifest " + m + " -o " + out, "not both");
  refused(std::string("batch ") + kTemplate + " --manifest " + m, "-o DIR");
  refused(std::string("batch ") + kTemplate + " --manifest " + m + " -o " + out + " --format stl", "stl");
  refused(std::string("batch ") + kTemplate + " --manifest " + m + " -o " + out + " --shard-count 2", "--shard-index");
  // An output folder that holds a target under an output's name: refused before any work.
  refused(std::string("batch ") + kTemplate + " " + shellQuote((dir / "box.off").string()) + " -o " + shellQuote(dir.string()) +
              " --format off",
          "box.off");
  CHECK(!fs::exists(dir / "out" / "summary.json"));

  const CommandResult late = runBatch(manifest, dir / "late", "--item-timeout 0.001");
  CHECK(late.exitCode == 3);
  const nlohmann::json summary = readJson(dir / "late" / "summary.json");
  for (const nlohmann::json& item : summary["items"]) CHECK_THAT(item["error"].get<std::string>(), Catch::Contains("timed out"));
}
