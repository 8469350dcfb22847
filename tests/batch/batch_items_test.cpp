// Manifests, item names, shards and keys: the parts of a batch that decide what is fitted where.
#include <catch2/catch.hpp>

#include <map>

#include "batch/batch_items.h"
#include "batch/batch_key.h"
#include "batch/batch_shard.h"
#include "core/errors.h"
#include "support/test_support.h"

using namespace sdm;
using namespace sdm::test;

namespace {

std::function<std::optional<std::string>(const char*)> environment(std::map<std::string, std::string> variables) {
  return [variables](const char* name) -> std::optional<std::string> {
    const auto it = variables.find(name);
    return it == variables.end() ? std::nullopt : std::optional<std::string>(it->second);
  };
}

std::string refusal(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a CSV manifest gives items with paths relative to its folder, names, features and seeds", "[batch]") {
  const auto dir = scratchDir("batch-manifest-csv");
  std::filesystem::create_directories(dir / "scans");
  writeFile(dir / "scans" / "a.off", "OFF\n");
  writeFile(dir / "m.csv", "target,name,features,seed\nscans/a.off,,f.json,7\n\"scans/b, c.ply\",bc,,\nsphere:L3,ball,,\n");
  const std::vector<BatchItem> items = readManifest((dir / "m.csv").string());
  REQUIRE(items.size() == 3);
  CHECK(items[0].target == (dir / "scans" / "a.off").string());
  CHECK(items[0].listedTarget == "scans/a.off");  // what the summary shows
  CHECK(items[0].name == "a");
  CHECK(items[0].features == (dir / "f.json").string());
  CHECK(items[0].seed == 7u);
  CHECK(items[1].target == (dir / "scans" / "b, c.ply").string());  // a quoted comma stays in the field
  CHECK(items[1].name == "bc");
  CHECK(!items[1].seed);
  CHECK(items[2].target == "sphere:L3");  // a primitive spec that names no file there
  CHECK(items[2].index == 2);
}

TEST_CASE("a JSON manifest gives the same items as the CSV one", "[batch]") {
  const auto dir = scratchDir("batch-manifest-json");
  writeFile(dir / "list.json", R"({"items": [{"target": "a.off", "seed": 3}, {"target": "b.off", "name": "bee"}]})");
  writeFile(dir / "bare.json", R"([{"target": "a.off", "seed": 3}, {"target": "b.off", "name": "bee"}])");
  for (const char* file : {"list.json", "bare.json"}) {
    const std::vector<BatchItem> items = readManifest((dir / file).string());
    REQUIRE(items.size() == 2);
    CHECK(items[0].name == "a");
    CHECK(items[0].seed == 3u);
    CHECK(items[1].name == "bee");
    CHECK(items[1].target == (dir / "b.off").string());
  }
}

TEST_CASE("a bad manifest is refused naming the file, the row and the problem", "[batch]") {
  const auto dir = scratchDir("batch-manifest-bad");
  const auto refused = [&](const std::string& name, const std::string& text) {
    writeFile(dir / name, text);
    return refusal([&] { readManifest((dir / name).string()); });
  };
  CHECK_THAT(refused("unknown.csv", "target,colour\na.off,red\n"), Catch::Contains("row 2") && Catch::Contains("unknown column 'colour'"));
  CHECK_THAT(refused("notarget.csv", "name\nx\n"), Catch::Contains("row 2: no target"));
  CHECK_THAT(refused("seed.csv", "target,seed\na.off,-1\n"), Catch::Contains("seed '-1'"));
  CHECK_THAT(refused("quote.csv", "target\n\"a.off\n"), Catch::Contains("malformed CSV"));
  CHECK_THAT(refused("empty.csv", ""), Catch::Contains("empty manifest"));
  CHECK_THAT(refused("header.csv", "target\n"), Catch::Contains("no items"));
  CHECK_THAT(refused("fields.csv", "target\na.off,b\n"), Catch::Contains("2 fields, but the header has 1"));
  CHECK_THAT(refused("broken.json", "[{\"target\": "), Catch::Contains("malformed JSON"));
  CHECK_THAT(refused("number.json", R"([{"target": 5}])"), Catch::Contains("item 0: 'target' must be a string"));
  CHECK_THAT(refused("twice.csv", "target\nx/a.off\ny/a.off\n"), Catch::Contains("items 0 and 1 are both named 'a'"));
  CHECK_THAT(refused("summary.csv", "target,name\na.off,summary\n"), Catch::Contains("summary files"));
  CHECK_THAT(refused("slash.csv", "target,name\na.off,../a\n"), Catch::Contains("not a plain file name"));
  CHECK_THAT(refused("list.txt", "target\na.off\n"), Catch::Contains(".csv or .json"));
}

TEST_CASE("shards partition the items whatever their count", "[batch]") {
  for (std::size_t count = 1; count <= 5; ++count)
    for (std::size_t item = 0; item < 17; ++item) {
      std::size_t holders = 0;
      for (std::size_t index = 0; index < count; ++index)
        holders += resolveShard(index, count, environment({})).holds(item) ? 1 : 0;
      CHECK(holders == 1);
    }
}

TEST_CASE("the shard comes from Slurm's array variables or a Kubernetes completion index", "[batch]") {
  const Shard slurm =
      resolveShard({}, {}, environment({{"SLURM_ARRAY_TASK_ID", "7"}, {"SLURM_ARRAY_TASK_MIN", "5"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}));
  CHECK(slurm.index == 2);
  CHECK(slurm.count == 4);
  const Shard indexed = resolveShard({}, 3, environment({{"JOB_COMPLETION_INDEX", "1"}}));
  CHECK(indexed.index == 1);
  CHECK(indexed.count == 3);
  const Shard flags = resolveShard(0, 2, environment({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "2"}}));
  CHECK(flags.index == 0);  // the flags win over the environment
  CHECK(!resolveShard({}, {}, environment({})).sharded());
  CHECK_THAT(refusal([] { resolveShard({}, {}, environment({{"JOB_COMPLETION_INDEX", "1"}})); }), Catch::Contains("--shard-count"));
  CHECK_THAT(refusal([] { resolveShard(4, 4, environment({})); }), Catch::Contains("only 4"));
  CHECK_THAT(refusal([] { resolveShard({}, 4, environment({})); }), Catch::Contains("--shard-index"));
  CHECK_THAT(refusal([] { resolveShard({}, {}, environment({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "2"}})); }),
             Catch::Contains("not a whole number"));
}

TEST_CASE("an item's key changes with the target's bytes, the seed and the options, and only then", "[batch]") {
  const auto dir = scratchDir("batch-key");
  BatchItem item;
  item.target = (dir / "t.off").string();
  writeFile(item.target, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const nlohmann::json options = {{"method", "sdm"}};
  const std::string key = batchItemKey("sphere:L2", item, 1, options);
  CHECK(key.size() == 16);
  CHECK(batchItemKey("sphere:L2", item, 1, options) == key);
  CHECK(batchItemKey("sphere:L2", item, 2, options) != key);
  CHECK(batchItemKey("sphere:L3", item, 1, options) != key);
  CHECK(batchItemKey("sphere:L2", item, 1, {{"method", "paper"}}) != key);
  writeFile(item.target, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 2 0\n3 0 1 2\n");
  CHECK(batchItemKey("sphere:L2", item, 1, options) != key);
}
