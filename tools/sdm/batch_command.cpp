// sdm batch TEMPLATE (TARGET... | --manifest M) -o DIR: fit one template onto many targets, so
// that every result shares its vertex numbering; resumable and shardable (host/batch/).

#include <cstdio>
#include <iostream>

#include "batch_run.h"
#include "commands.h"
#include "batch/batch_summary.h"
#include "core/peak_memory.h"
#include "core/errors.h"
#include "core/stopwatch.h"

namespace sdm::cli {
namespace {

struct BatchCommandOptions {
  BatchRequest request;
  std::string summarize;
};

std::string clockText(double seconds) {
  const long s = long(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return text;
}

// What each finished item says on stderr: a line (auto), a JSON object per line (json), nothing (none).
BatchListener progressListener(const std::string& mode) {
  if (mode == "none") return {};
  const bool json = mode == "json";
  if (!json && mode != "auto") throw InputError("--progress: unknown mode '" + mode + "' (auto, json or none)");
  return [json](const BatchCounts& c, const ItemOutcome* item) {
    if (json) {
      std::fprintf(stderr, "%s\n", batchProgressJson(c, item).dump().c_str());
      return;
    }
    const std::size_t left = c.total - c.finished;
    std::string what = item ? item->item.name + (item->status == ItemStatus::Ok ? (item->kept ? " kept" : " ok") : " failed: " + item->error) : "";
    std::fprintf(stderr, "sdm batch: [%zu/%zu] %s; %zu failed, %zu left%s\n", c.finished, c.total, what.c_str(), c.failed, left,
                 c.etaSeconds >= 0.0 && left > 0 ? (", about " + clockText(c.etaSeconds) + " to go").c_str() : "");
  };
}

int summarizeFolder(const std::string& dir) {
  const MergedSummary merged = mergeShardSummaries(dir);
  if (!merged.missing.empty()) {
    std::string list;
    for (std::size_t i : merged.missing) list += (list.empty() ? "" : ", ") + std::to_string(i);
    std::fprintf(stderr, "sdm batch: %s: shards %s have not written their summaries; nothing merged\n", dir.c_str(), list.c_str());
    return 3;
  }
  writeSummary(merged.summary, dir, Shard{});
  std::cout << summaryTable(merged.summary, dir);
  const nlohmann::json& counts = merged.summary["counts"];
  std::fprintf(stderr, "sdm batch: merged %s/summary.json: %zu of %zu items ok\n", dir.c_str(), counts["ok"].get<std::size_t>(),
               counts["items"].get<std::size_t>());
  return counts["failed"].get<std::size_t>() > 0 ? 3 : 0;
}

int runBatchCommand(BatchCommandOptions& o) {
  if (!o.summarize.empty()) {
    if (!o.request.templateInput.empty() || !o.request.outputDir.empty()) throw InputError("--summarize DIR takes no template, targets or -o");
    return summarizeFolder(o.summarize);
  }
  const BatchRequest& r = o.request;
  checkBatchRequest(r);
  const BatchListener listener = progressListener(r.flags.progress);
  const auto started = Clock::now();
  const BatchRun run = runBatchRequest(r, listener);
  const nlohmann::json& summary = run.summary;
  const BatchSettings& settings = run.settings;
  std::cout << summaryTable(summary, settings.outputDir);
  const nlohmann::json& counts = summary["counts"];
  std::fprintf(stderr, "sdm batch: %zu of %zu items ok, %zu failed, in %.1f s with %d jobs; peak memory %.0f MB; %s\n",
               counts["ok"].get<std::size_t>(), counts["items"].get<std::size_t>(), counts["failed"].get<std::size_t>(),
               secondsSince(started), std::min<int>(settings.jobs, int(run.outcomes)), peakMemoryMegabytes(),
               summaryPath(settings.outputDir, settings.shard).c_str());
  return counts["failed"].get<std::size_t>() > 0 ? 3 : 0;
}

}  // namespace

void addBatchCommand(CLI::App& app) {
  auto o = std::make_shared<BatchCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "batch", "Fit TEMPLATE onto many targets (resumable, shardable); exit 0 all ok, 3 some items failed, 2 bad arguments");
  command->add_option("TEMPLATE", o->request.templateInput, "Template mesh file or primitive (sphere:L5, ...)");
  command->add_option("TARGET", o->request.targets, "Target files (or give --manifest)");
  addBatchOptions(command, o->request);
  command->add_option("--summarize", o->summarize, "Merge the shard summaries in DIR into DIR/summary.json and summary.txt");
  addFitFlags(command, o->request.flags,
              "Progress on stderr: auto (a line per finished item, with the time left), json (an object per item) or none");
  command->callback([o] {
    const int code = runBatchCommand(*o);
    if (code != 0) throw CommandExit{code};
  });
}

}  // namespace sdm::cli
