// sdm batch TEMPLATE (TARGET... | --manifest M) -o DIR: fit one template onto many targets, so
// that every result shares its vertex numbering; resumable and shardable (host/batch/).
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include "commands.h"
#include "fit_flags.h"
#include "option_ranges.h"
#include "output_checks.h"
#include "batch/batch_items.h"
#include "batch/batch_runner.h"
#include "batch/batch_summary.h"
#include "core/errors.h"
#include "core/stopwatch.h"
#include "io/atomic_file.h"
#include "vulkan/backend_factory.h"

namespace sdm::cli {
namespace {

namespace fs = std::filesystem;

struct BatchCommandOptions {
  FitFlags flags;
  std::string templateInput, manifest, outputDir, summarize, format = "glb";
  std::vector<std::string> targets;
  int jobs = 0;
  double itemTimeout = 0.0;
  std::optional<std::size_t> shardIndex, shardCount;
};

std::optional<std::string> environmentVariable(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::optional<std::string>(value) : std::nullopt;
}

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
    const std::size_t left = c.total - c.finished;
    if (json) {
      nlohmann::json line = {{"finished", c.finished}, {"failed", c.failed}, {"kept", c.kept}, {"left", left},
                             {"elapsed_s", c.elapsedSeconds}, {"eta_s", c.etaSeconds >= 0.0 ? nlohmann::json(c.etaSeconds) : nullptr}};
      if (item) line["item"] = {{"name", item->item.name}, {"status", item->status == ItemStatus::Ok ? "ok" : "failed"},
                                {"kept", item->kept}, {"seconds", item->seconds}};
      std::fprintf(stderr, "%s\n", line.dump().c_str());
      return;
    }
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

// Every item's files can be written, and none of them is an input.
void checkItemOutputs(std::span<const BatchItem> items, const BatchSettings& settings, const BatchCommandOptions& o) {
  for (const BatchItem& item : items) {
    if (!settings.shard.holds(item.index)) continue;
    for (const fs::path& output : {itemMeshPath(settings, item), itemReportPath(settings, item)}) {
      checkOutputDestination(output, "-o");
      for (const std::string& input : {o.templateInput, o.manifest, item.target, item.features})
        if (!input.empty() && fs::exists(input)) refuseOverwritingInput(output, input);
    }
  }
}

int runBatchCommand(BatchCommandOptions& o) {
  if (!o.summarize.empty()) {
    if (!o.templateInput.empty() || !o.outputDir.empty()) throw InputError("--summarize DIR takes no template, targets or -o");
    return summarizeFolder(o.summarize);
  }
  if (o.templateInput.empty()) throw InputError("sdm batch: give a TEMPLATE (or --summarize DIR)");
  if (o.outputDir.empty()) throw InputError("sdm batch: give the output folder with -o DIR");
  if (o.targets.empty() == o.manifest.empty()) throw InputError("sdm batch: give either TARGET files or --manifest M, not both or neither");
  requireWritableMeshFormat("item." + o.format);
  FitRequest base;
  base.templateInput = o.templateInput;
  applyFitFlags(o.flags, base);
  const BatchListener listener = progressListener(o.flags.progress);
  const std::vector<BatchItem> items = o.manifest.empty() ? itemsFromTargets(o.targets) : readManifest(o.manifest);

  BatchSettings settings;
  settings.outputDir = o.outputDir;
  settings.meshExtension = "." + o.format;
  settings.itemTimeoutSeconds = o.itemTimeout;
  settings.shard = resolveShard(o.shardIndex, o.shardCount, environmentVariable);
  settings.fitSettings = fitSettingsJson(o.flags);
  settings.fitSettings["format"] = o.format;
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  settings.jobs = o.jobs > 0 ? o.jobs : cores;
  std::error_code error;
  fs::create_directories(settings.outputDir, error);
  if (error) throw InputError(o.outputDir + ": cannot make the output folder (" + error.message() + ") (-o)");
  checkItemOutputs(items, settings, o);

  const int threads = fitThreads(o.flags);
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  const auto started = Clock::now();
  PreparedTemplate prepared = prepareTemplate(o.templateInput);
  if (base.options.method == FitMethod::Sdm) shareTemplateSphereMap(prepared, base.options.finishLambda);
  const BackendMaker makeFitBackend = [&o, threads](std::string& description) {
    return makeBackend(o.flags.backend, o.flags.device, threads, description);
  };
  const std::vector<ItemOutcome> outcomes = runBatch(prepared, base, items, settings, makeFitBackend, listener);
  const nlohmann::json summary = batchSummary(o.templateInput, outcomes, settings.shard, items.size());
  writeSummary(summary, settings.outputDir, settings.shard);
  std::cout << summaryTable(summary, settings.outputDir);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const nlohmann::json& counts = summary["counts"];
  std::fprintf(stderr, "sdm batch: %zu of %zu items ok, %zu failed, in %.1f s with %d jobs; peak memory %.0f MB; %s\n",
               counts["ok"].get<std::size_t>(), counts["items"].get<std::size_t>(), counts["failed"].get<std::size_t>(),
               secondsSince(started), std::min<int>(settings.jobs, int(outcomes.size())), double(usage.ru_maxrss) / 1024.0,
               summaryPath(settings.outputDir, settings.shard).c_str());
  return counts["failed"].get<std::size_t>() > 0 ? 3 : 0;
}

}  // namespace

void addBatchCommand(CLI::App& app) {
  auto o = std::make_shared<BatchCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "batch", "Fit TEMPLATE onto many targets (resumable, shardable); exit 0 all ok, 3 some items failed, 2 bad arguments");
  command->add_option("TEMPLATE", o->templateInput, "Template mesh file or primitive (sphere:L5, ...)");
  command->add_option("TARGET", o->targets, "Target files (or give --manifest)");
  command->add_option("--manifest", o->manifest, "CSV or JSON list of items: target, and optionally name, features, seed");
  command->add_option("-o,--output", o->outputDir, "Output folder: NAME.glb and NAME.json per item, summary.json, summary.txt");
  command->add_option("--format", o->format, "Mesh format of the outputs: glb, gltf, obj, ply or off")->capture_default_str();
  command->add_option("--jobs", o->jobs, "Fits at once (default 0: one per core; memory grows with each)")->check(within(ranges::kJobs));
  command->add_option("--item-timeout", o->itemTimeout, "Seconds after which a fit stops and its item fails (0: none)")
      ->check(within(ranges::kItemTimeout));
  command->add_option("--shard-index", o->shardIndex, "This process's shard (default: SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX)");
  command->add_option("--shard-count", o->shardCount, "Shards in all (default: SLURM_ARRAY_TASK_COUNT)")->check(within(ranges::kShardCount));
  command->add_option("--summarize", o->summarize, "Merge the shard summaries in DIR into DIR/summary.json and summary.txt");
  addFitFlags(command, o->flags, "Progress on stderr: auto (a line per finished item, with the time left), json (an object per item) or none");
  command->callback([o] {
    const int code = runBatchCommand(*o);
    if (code != 0) throw CommandExit{code};
  });
}

}  // namespace sdm::cli
