#include "batch/batch_summary.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "io/atomic_file.h"

namespace sdm {
namespace {

namespace fs = std::filesystem;

const char* statusName(ItemStatus status) { return status == ItemStatus::Ok ? "ok" : "failed"; }

nlohmann::json countsOf(const nlohmann::json& items) {
  std::size_t ok = 0, failed = 0;
  for (const nlohmann::json& item : items) (item["status"] == "ok" ? ok : failed)++;
  return {{"items", items.size()}, {"ok", ok}, {"failed", failed}};
}

std::string shardStem(const Shard& shard) {
  return shard.sharded() ? "summary.shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) : "summary";
}

void writeText(const fs::path& path, const std::string& text) {
  AtomicOutputFile file(path);
  file.stream() << text;
  file.commit();
}

double reportSeconds(const fs::path& report) {
  std::ifstream in(report, std::ios::binary);
  if (!in) return -1.0;
  try {
    return nlohmann::json::parse(in).value("wall_seconds", -1.0);
  } catch (const nlohmann::json::exception&) {
    return -1.0;
  }
}

}  // namespace

nlohmann::json batchSummary(const std::string& templateInput, std::span<const ItemOutcome> outcomes, const Shard& shard,
                            std::size_t totalItems) {
  nlohmann::json items = nlohmann::json::array();
  for (const ItemOutcome& o : outcomes) {
    nlohmann::json item = {{"index", o.item.index}, {"name", o.item.name}, {"target", o.item.listedTarget},
                           {"status", statusName(o.status)}, {"key", o.key}};
    if (!o.item.listedFeatures.empty()) item["features"] = o.item.listedFeatures;
    if (o.item.seed) item["seed"] = *o.item.seed;
    if (o.status == ItemStatus::Ok) item["quality"] = o.quality, item["output"] = o.output;
    else item["error"] = o.error;
    items.push_back(std::move(item));
  }
  nlohmann::json summary = {{"template", templateInput}, {"counts", countsOf(items)}, {"items", std::move(items)}};
  if (shard.sharded()) summary["shard"] = {{"index", shard.index}, {"count", shard.count}, {"items_in_batch", totalItems}};
  return summary;
}

fs::path summaryPath(const fs::path& dir, const Shard& shard) { return dir / (shardStem(shard) + ".json"); }

std::string summaryTable(const nlohmann::json& summary, const fs::path& dir) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-24s %-7s %7s %8s %9s %7s %7s %8s\n", "item", "status", "flipped", "crossing",
                "coverage%", "p95%", "max%", "seconds");
  out << line;
  for (const nlohmann::json& item : summary["items"]) {
    const std::string name = item["name"];
    const double seconds = item["status"] == "ok" ? reportSeconds(dir / (name + ".json")) : -1.0;
    const std::string time = seconds >= 0.0 ? std::to_string(int(seconds * 10.0 + 0.5) / 10) + "." +
                                                  std::to_string(int(seconds * 10.0 + 0.5) % 10)
                                            : "-";
    if (item["status"] == "ok") {
      const nlohmann::json& q = item["quality"];
      std::snprintf(line, sizeof line, "%-24s %-7s %7zu %8zu %9.2f %7.3f %7.3f %8s\n", name.c_str(), "ok",
                    q["flipped_faces"].get<std::size_t>(), q["self_intersecting_pairs"].get<std::size_t>(),
                    100.0 * q["coverage"].get<double>(), q["p95_percent"].get<double>(), q["max_percent"].get<double>(),
                    time.c_str());
      out << line;
    } else {
      std::snprintf(line, sizeof line, "%-24s %-7s ", name.c_str(), "failed");
      out << line << item["error"].get<std::string>() << "\n";
    }
  }
  const nlohmann::json& counts = summary["counts"];
  out << counts["ok"].get<std::size_t>() << " of " << counts["items"].get<std::size_t>() << " items ok, "
      << counts["failed"].get<std::size_t>() << " failed\n";
  return out.str();
}

MergedSummary mergeShardSummaries(const fs::path& dir) {
  const std::regex pattern(R"(summary\.shard-(\d+)-of-(\d+)\.json)");
  std::map<std::size_t, nlohmann::json> shards;
  std::size_t count = 0;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    std::smatch match;
    if (!std::regex_match(name, match, pattern)) continue;
    const std::size_t index = std::stoul(match[1]), of = std::stoul(match[2]);
    if (count != 0 && of != count)
      throw InputError(dir.string() + ": shard summaries of " + std::to_string(count) + " and of " + std::to_string(of) +
                       " shards are both here (remove the older run's)");
    count = of;
    std::ifstream in(entry.path(), std::ios::binary);
    try {
      shards[index] = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
      throw InputError(entry.path().string() + ": malformed shard summary");
    }
  }
  if (error) throw InputError(dir.string() + ": cannot read the folder (" + error.message() + ")");
  if (shards.empty()) throw InputError(dir.string() + ": no shard summaries (summary.shard-I-of-N.json) to merge");
  MergedSummary merged;
  for (std::size_t i = 0; i < count; ++i)
    if (!shards.count(i)) merged.missing.push_back(i);
  std::map<std::size_t, nlohmann::json> items;
  std::string templateInput;
  std::size_t total = 0;
  for (const auto& [index, shard] : shards) {
    const std::string t = shard.value("template", "");
    const std::size_t n = shard.contains("shard") ? shard["shard"].value("items_in_batch", std::size_t(0)) : 0;
    if (!templateInput.empty() && (t != templateInput || n != total))
      throw InputError(dir.string() + ": shard " + std::to_string(index) + " comes from another batch (template or item count differs)");
    templateInput = t, total = n;
    for (const nlohmann::json& item : shard["items"]) items[item["index"].get<std::size_t>()] = item;
  }
  nlohmann::json list = nlohmann::json::array();
  for (auto& [index, item] : items) list.push_back(std::move(item));
  merged.summary = {{"template", templateInput}, {"counts", countsOf(list)}, {"items", std::move(list)}};
  return merged;
}

void writeSummary(const nlohmann::json& summary, const fs::path& dir, const Shard& shard) {
  writeText(summaryPath(dir, shard), summary.dump(2) + "\n");
  writeText(dir / (shardStem(shard) + ".txt"), summaryTable(summary, dir));
}

}  // namespace sdm
