#include "batch_run.h"

#include <tbb/global_control.h>

#include <cstdlib>
#include <filesystem>
#include <thread>

#include "batch/batch_summary.h"
#include "core/errors.h"
#include "io/atomic_file.h"
#include "option_ranges.h"
#include "output_checks.h"
#include "vulkan/backend_factory.h"

namespace sdm::cli {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> environmentVariable(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::optional<std::string>(value) : std::nullopt;
}

// Every item's files can be written, and none of them is an input.
void checkItemOutputs(std::span<const BatchItem> items, const BatchSettings& settings, const BatchRequest& r) {
  for (const BatchItem& item : items) {
    if (!settings.shard.holds(item.index)) continue;
    for (const fs::path& output : {itemMeshPath(settings, item), itemReportPath(settings, item)}) {
      checkOutputDestination(output, "-o");
      for (const std::string& input : {r.templateInput, r.manifest, item.target, item.features})
        if (!input.empty() && fs::exists(input)) refuseOverwritingInput(output, input);
    }
  }
}

}  // namespace

void addBatchOptions(CLI::App* command, BatchRequest& r) {
  command->add_option("--manifest", r.manifest, "CSV or JSON list of items: target, and optionally name, features, seed");
  command->add_option("-o,--output", r.outputDir, "Output folder: NAME.glb and NAME.json per item, summary.json, summary.txt");
  command->add_option("--format", r.format, "Mesh format of the outputs: glb, gltf, obj, ply or off")->capture_default_str();
  command->add_option("--jobs", r.jobs, "Fits at once (default 0: one per core; memory grows with each)")->check(within(ranges::kJobs));
  command->add_option("--item-timeout", r.itemTimeout, "Seconds after which a fit stops and its item fails (0: none)")
      ->check(within(ranges::kItemTimeout));
  command->add_option("--shard-index", r.shardIndex, "This process's shard (default: SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX)");
  command->add_option("--shard-count", r.shardCount, "Shards in all (default: SLURM_ARRAY_TASK_COUNT)")->check(within(ranges::kShardCount));
}

void checkBatchRequest(const BatchRequest& r) {
  if (r.templateInput.empty()) throw InputError("sdm batch: give a TEMPLATE (or --summarize DIR)");
  if (r.outputDir.empty()) throw InputError("sdm batch: give the output folder with -o DIR");
  if (r.targets.empty() == r.manifest.empty()) throw InputError("sdm batch: give either TARGET files or --manifest M, not both or neither");
  requireWritableMeshFormat("item." + r.format);
}

nlohmann::json batchProgressJson(const BatchCounts& c, const ItemOutcome* item) {
  nlohmann::json line = {{"finished", c.finished}, {"failed", c.failed}, {"kept", c.kept}, {"left", c.total - c.finished},
                         {"elapsed_s", c.elapsedSeconds}, {"eta_s", c.etaSeconds >= 0.0 ? nlohmann::json(c.etaSeconds) : nullptr}};
  if (item) line["item"] = {{"name", item->item.name}, {"status", item->status == ItemStatus::Ok ? "ok" : "failed"},
                            {"kept", item->kept}, {"seconds", item->seconds}};
  return line;
}

BatchRun runBatchRequest(const BatchRequest& r, const BatchListener& listener) {
  checkBatchRequest(r);
  FitRequest base;
  base.templateInput = r.templateInput;
  applyFitFlags(r.flags, base);
  const std::vector<BatchItem> items = r.manifest.empty() ? itemsFromTargets(r.targets) : readManifest(r.manifest);

  BatchRun run;
  BatchSettings& settings = run.settings;
  settings.outputDir = r.outputDir;
  settings.meshExtension = "." + r.format;
  settings.itemTimeoutSeconds = r.itemTimeout;
  settings.interrupt = r.interrupt;
  settings.shard = resolveShard(r.shardIndex, r.shardCount, environmentVariable);
  settings.fitSettings = fitSettingsJson(r.flags);
  settings.fitSettings["format"] = r.format;
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  settings.jobs = r.jobs > 0 ? r.jobs : cores;
  std::error_code error;
  fs::create_directories(settings.outputDir, error);
  if (error) throw InputError(r.outputDir + ": cannot make the output folder (" + error.message() + ") (-o)");
  checkItemOutputs(items, settings, r);

  const int threads = fitThreads(r.flags);
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  PreparedTemplate prepared = prepareTemplate(r.templateInput);
  if (base.options.method == FitMethod::Sdm) shareTemplateSphereMap(prepared, base.options.finishLambda);
  const BackendMaker makeFitBackend = [&r, threads](std::string& description) {
    return makeBackend(r.flags.backend, r.flags.device, threads, description);
  };
  const std::vector<ItemOutcome> outcomes = runBatch(prepared, base, items, settings, makeFitBackend, listener);
  run.outcomes = outcomes.size();
  run.summary = batchSummary(r.templateInput, outcomes, settings.shard, items.size());
  writeSummary(run.summary, settings.outputDir, settings.shard);
  return run;
}

}  // namespace sdm::cli
