#pragma once
// A batch of fits of one template in one process: `jobs` fits at a time, each on its own thread
// with its own backend, the template read, checked and sphere-mapped once for all of them.
//
// Every item writes DIR/NAME.EXT (the fitted mesh) and then DIR/NAME.json (its report, carrying
// the item's key, batch_key.h), each atomically: a report on disk means the item is finished. An
// item whose mesh and report exist with the same key is kept as it is, so a rerun after a kill
// fits only what was not finished. A failing item (a bad target, a timeout) is recorded and the
// others go on. A fit's result does not depend on the threads or on what runs beside it, so the
// same items give the same bytes whatever `jobs` is.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "batch/batch_items.h"
#include "batch/batch_shard.h"
#include "fit/fit_backend.h"
#include "pipeline/fit_job.h"

namespace sdm {

/// A question the batch asks on the thread that called runBatch, every `periodSeconds` while its
/// fits run: whether it is to stop (Ctrl-C in Python). What `check` throws stops the batch.
struct InterruptCheck {
  std::function<void()> check;  // empty: the batch is not asked
  double periodSeconds = 0.0;
};

struct BatchSettings {
  std::filesystem::path outputDir;
  std::string meshExtension = ".glb";
  int jobs = 1;
  double itemTimeoutSeconds = 0.0;  // 0: none; a fit past it stops at its next progress check
  Shard shard;
  nlohmann::json fitSettings;  // every option that moves a fit, for the items' keys
  InterruptCheck interrupt;
};

enum class ItemStatus { Ok, Failed };

struct ItemOutcome {
  BatchItem item;
  ItemStatus status = ItemStatus::Failed;
  bool kept = false;   // finished by an earlier run with the same key
  std::string error;   // why it failed: the one-line message
  std::string key;
  std::string output;      // the fitted mesh's file name in the output folder
  nlohmann::json quality;  // the summary's figures (batchQualityFigures)
  double seconds = 0.0;    // this item's wall time, from its report
};

struct BatchCounts {
  std::size_t total = 0, finished = 0, failed = 0, kept = 0;
  double elapsedSeconds = 0.0;
  double etaSeconds = -1.0;  // < 0: not known yet
};

/// A backend for one worker, with the line that describes it for the reports.
using BackendMaker = std::function<std::unique_ptr<FitBackend>(std::string& description)>;
using BatchListener = std::function<void(const BatchCounts&, const ItemOutcome* justFinished)>;

/// The figures a summary lists from a report's "quality": flipped, degenerate, crossing,
/// coverage, p95 and max (in % of the target's diagonal).
nlohmann::json batchQualityFigures(const nlohmann::json& quality);

/// The item's files: DIR/NAME.EXT and DIR/NAME.json.
std::filesystem::path itemMeshPath(const BatchSettings& settings, const BatchItem& item);
std::filesystem::path itemReportPath(const BatchSettings& settings, const BatchItem& item);

/// Runs the items of settings.shard that are not finished already; `base` holds the options
/// every item shares (its target, features and seed are the item's). `listener` hears of every
/// item finished, from the threads that finish them, one at a time. Returns the shard's items in
/// order. When settings.interrupt.check throws, the running fits stop at their next progress
/// check, no further item starts, and runBatch rethrows it once every worker has stopped: the
/// finished items' files are on disk, the unfinished ones left no file, and no summary is written.
std::vector<ItemOutcome> runBatch(const PreparedTemplate& prepared, const FitRequest& base, std::span<const BatchItem> items,
                                  const BatchSettings& settings, const BackendMaker& makeBackend,
                                  const BatchListener& listener);

}  // namespace sdm
