#pragma once
// What `sdm batch` does between parsing its arguments and printing its table, shared with the
// Python module's sdm.batch so that both check the same arguments, write the same files and
// return the same summary: the options (addBatchOptions), the argument checks, the items and
// their output checks, the run and summary.json / summary.txt.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "batch/batch_runner.h"
#include "fit_flags.h"

namespace sdm::cli {

struct BatchRequest {
  FitFlags flags;
  std::string templateInput, manifest, outputDir, format = "glb";
  std::vector<std::string> targets;
  int jobs = 0;
  double itemTimeout = 0.0;
  std::optional<std::size_t> shardIndex, shardCount;
  InterruptCheck interrupt;  // asked while the fits run (BatchSettings::interrupt)
};

struct BatchRun {
  nlohmann::json summary;  // what summary.json holds
  BatchSettings settings;
  std::size_t outcomes = 0;  // the items this shard ran or kept
};

/// Registers the batch's own options beside the inputs (--manifest, -o, --format, --jobs,
/// --item-timeout, --shard-index, --shard-count), writing into `request`; the fit's options
/// (addFitFlags, into request.flags) come after the caller's own.
void addBatchOptions(CLI::App* command, BatchRequest& request);

/// Throws InputError (the CLI's message) for a missing template or output folder, targets and
/// a manifest both given or neither, or a format sdm does not write.
void checkBatchRequest(const BatchRequest& request);

/// The object `--progress json` prints for each finished item (and for the start, item null).
nlohmann::json batchProgressJson(const BatchCounts& counts, const ItemOutcome* item);

/// Checks the request, reads the items, checks their outputs, runs the shard's items with
/// `listener` and writes the summary. Throws InputError for bad input found before any fit.
BatchRun runBatchRequest(const BatchRequest& request, const BatchListener& listener);

}  // namespace sdm::cli
