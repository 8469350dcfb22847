#include "batch/batch_runner.h"

#include <signal.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <thread>

#include "batch/batch_key.h"
#include "core/errors.h"
#include "core/stopwatch.h"
#include "io/atomic_file.h"
#include "io/mesh_io.h"
#include "pipeline/fit_run.h"

namespace sdm {
namespace {

namespace fs = std::filesystem;

struct ItemTimedOut : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct BatchStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A fit's progress, heard only to stop it: once its time is up, or once the batch is stopping.
class DeadlineProgress final : public ProgressSink {
 public:
  DeadlineProgress(double seconds, const std::atomic<bool>& stopping)
      : limited_(seconds > 0.0), seconds_(seconds), stopping_(stopping) {}
  void step(const std::string&, double, double, const char*) override { check(); }
  void done(const std::string&) override { check(); }

 private:
  void check() const {
    if (stopping_.load(std::memory_order_relaxed)) throw BatchStopped("the batch is stopping");
    if (limited_ && secondsSince(started_) > seconds_) {
      char text[96];
      std::snprintf(text, sizeof text, "timed out after %.0f s (--item-timeout)", seconds_);
      throw ItemTimedOut(text);
    }
  }
  bool limited_;
  double seconds_;
  const std::atomic<bool>& stopping_;
  Clock::time_point started_ = Clock::now();
};

std::optional<nlohmann::json> readReport(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// The temporaries an earlier run killed before its commit left beside the item's files (see
// atomic_file.cpp: ".NAME.tmp-PID-TAG"); a live process's are left alone.
void removeStaleTemporaries(const fs::path& destination) {
  const std::string prefix = "." + destination.filename().string() + ".tmp-";
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(destination.parent_path(), error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && (::kill(pid_t(pid), 0) == 0 || errno != ESRCH)) continue;
    fs::remove(entry.path(), error);
  }
}

class Runner {
 public:
  Runner(const PreparedTemplate& prepared, const FitRequest& base, const BatchSettings& settings, const BatchListener& listener)
      : prepared_(prepared), base_(base), settings_(settings), listener_(listener) {}

  // An item finished by an earlier run with the same key: its mesh exists and its report says so.
  bool keep(ItemOutcome& outcome) const {
    const fs::path mesh = itemMeshPath(settings_, outcome.item), reportPath = itemReportPath(settings_, outcome.item);
    if (!fs::is_regular_file(mesh)) return false;
    const std::optional<nlohmann::json> report = readReport(reportPath);
    if (!report || !report->contains("batch") || (*report)["batch"].value("key", "") != outcome.key) return false;
    outcome.status = ItemStatus::Ok;
    outcome.kept = true;
    outcome.quality = batchQualityFigures((*report)["quality"]);
    outcome.seconds = report->value("wall_seconds", 0.0);
    return true;
  }

  void fit(ItemOutcome& outcome, FitBackend& backend, const std::string& backendDescription) const {
    const BatchItem& item = outcome.item;
    const fs::path meshPath = itemMeshPath(settings_, item), reportPath = itemReportPath(settings_, item);
    removeStaleTemporaries(meshPath);
    removeStaleTemporaries(reportPath);
    const auto started = Clock::now();
    FitRequest request = base_;
    request.targetInput = item.target;
    request.featuresFile = item.features;
    if (item.seed) request.options.seed = *item.seed;
    DeadlineProgress progress(settings_.itemTimeoutSeconds, stopping_);
    const PreparedFit fitInputs = prepareFit(prepared_, request);
    resolveParameters(request.options, fitInputs.problem.start.size(), fitInputs.target->controlPoints().size());
    const CompletedFit fitted = completeFit(fitInputs, request.options, backend, progress);
    writeMesh(fitted.mesh, meshPath);
    FitTimes times;
    times.fitSeconds = secondsSince(started);
    const auto measuring = Clock::now();
    const QualityReport quality = measureFit(fitInputs, fitted, request.options.seed);
    times.qualitySeconds = secondsSince(measuring);
    nlohmann::json report = fitReport(fitInputs, fitted, quality, times, meshPath.string(), backendDescription);
    report["batch"] = {{"key", outcome.key}, {"item", item.name}, {"index", item.index}};
    AtomicOutputFile file(reportPath);
    file.stream() << report.dump(2) << "\n";
    file.commit();
    outcome.status = ItemStatus::Ok;
    outcome.quality = batchQualityFigures(report["quality"]);
    outcome.seconds = times.fitSeconds;
  }

  // False when the batch stopped the fit: the item is neither finished nor failed.
  bool fitOrRecordFailure(ItemOutcome& outcome, FitBackend& backend, const std::string& backendDescription) const {
    try {
      fit(outcome, backend, backendDescription);
    } catch (const BatchStopped&) {
      return false;
    } catch (const InputError& e) {
      outcome.error = e.what();
    } catch (const ItemTimedOut& e) {
      outcome.error = e.what();
    } catch (const std::bad_alloc&) {
      outcome.error = "out of memory";
    } catch (const std::exception& e) {
      outcome.error = std::string("internal error: ") + e.what();
    }
    return true;
  }

  bool stopping() const { return stopping_.load(); }
  void stop() { stopping_.store(true); }

  void finished(const ItemOutcome& outcome, BatchCounts& counts, std::size_t fittedBefore) {
    std::lock_guard lock(mutex_);
    ++counts.finished;
    if (outcome.status == ItemStatus::Failed) ++counts.failed;
    counts.elapsedSeconds = secondsSince(started_);
    const std::size_t fitted = counts.finished - counts.kept - fittedBefore;
    const std::size_t left = counts.total - counts.finished;
    counts.etaSeconds = fitted > 0 ? counts.elapsedSeconds / double(fitted) * double(left) : -1.0;
    if (listener_) listener_(counts, &outcome);
  }

  const PreparedTemplate& prepared_;
  const FitRequest& base_;
  const BatchSettings& settings_;
  const BatchListener& listener_;
  std::mutex mutex_;
  std::atomic<bool> stopping_{false};
  Clock::time_point started_ = Clock::now();
};

// Runs work(w) for every worker w on threads of its own while this thread asks `interrupt` every
// period; what it throws stops the runner and is rethrown once every worker has returned.
void runWorkersAsked(std::size_t workers, const std::function<void(std::size_t)>& work, const InterruptCheck& interrupt,
                     Runner& runner) {
  std::mutex mutex;
  std::condition_variable allReturned;
  std::size_t running = workers;
  std::vector<std::thread> threads;
  for (std::size_t w = 0; w < workers; ++w)
    threads.emplace_back([&, w] {
      work(w);
      const std::lock_guard lock(mutex);
      if (--running == 0) allReturned.notify_one();
    });
  std::exception_ptr reason;
  const auto period = std::chrono::duration<double>(interrupt.periodSeconds);
  std::unique_lock lock(mutex);
  while (running > 0 && !reason) {
    lock.unlock();
    try {
      interrupt.check();
    } catch (...) {
      reason = std::current_exception();
      runner.stop();
    }
    lock.lock();
    allReturned.wait_for(lock, period, [&] { return running == 0; });
  }
  lock.unlock();
  for (std::thread& t : threads) t.join();
  if (reason) std::rethrow_exception(reason);
}

}  // namespace

nlohmann::json batchQualityFigures(const nlohmann::json& quality) {
  const nlohmann::json& distance = quality.at("output_to_target");
  return {{"flipped_faces", quality.at("flipped_faces")},
          {"degenerate_faces", quality.at("degenerate_faces")},
          {"self_intersecting_pairs", quality.at("self_intersecting_pairs")},
          {"coverage", quality.at("coverage")},
          {"p95_percent", distance.at("p95_percent")},
          {"max_percent", distance.at("max_percent")}};
}

fs::path itemMeshPath(const BatchSettings& settings, const BatchItem& item) {
  return settings.outputDir / (item.name + settings.meshExtension);
}

fs::path itemReportPath(const BatchSettings& settings, const BatchItem& item) {
  return settings.outputDir / (item.name + ".json");
}

std::vector<ItemOutcome> runBatch(const PreparedTemplate& prepared, const FitRequest& base, std::span<const BatchItem> items,
                                  const BatchSettings& settings, const BackendMaker& makeBackend,
                                  const BatchListener& listener) {
  Runner runner(prepared, base, settings, listener);
  std::vector<ItemOutcome> outcomes;
  for (const BatchItem& item : items)
    if (settings.shard.holds(item.index)) {
      ItemOutcome outcome;
      outcome.item = item;
      outcome.output = itemMeshPath(settings, item).filename().string();
      outcomes.push_back(std::move(outcome));
    }
  BatchCounts counts;
  counts.total = outcomes.size();
  // Keys and kept items first: a key needs the inputs' bytes, and an unreadable one fails its item.
  std::vector<std::size_t> toFit;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    ItemOutcome& outcome = outcomes[i];
    try {
      outcome.key = batchItemKey(prepared.input, outcome.item, outcome.item.seed.value_or(base.options.seed), settings.fitSettings);
      if (runner.keep(outcome)) {
        ++counts.kept;
        runner.finished(outcome, counts, 0);
        continue;
      }
      toFit.push_back(i);
    } catch (const InputError& e) {
      outcome.error = e.what();
      runner.finished(outcome, counts, 0);
    }
  }
  const std::size_t finishedBefore = counts.finished - counts.kept;  // failed before fitting
  const int workers = std::max(1, std::min(settings.jobs, int(toFit.size())));
  const std::size_t workerCount = std::size_t(workers);
  std::vector<std::unique_ptr<FitBackend>> backends(workerCount);
  std::vector<std::string> descriptions(workerCount);
  for (std::size_t w = 0; w < workerCount && !toFit.empty(); ++w) backends[w] = makeBackend(descriptions[w]);
  std::atomic<std::size_t> next{0};
  const std::function<void(std::size_t)> work = [&](std::size_t w) {
    for (std::size_t k = next++; k < toFit.size() && !runner.stopping(); k = next++) {
      ItemOutcome& outcome = outcomes[toFit[k]];
      if (runner.fitOrRecordFailure(outcome, *backends[w], descriptions[w])) runner.finished(outcome, counts, finishedBefore);
    }
  };
  if (toFit.empty()) return outcomes;
  if (settings.interrupt.check) {
    runWorkersAsked(workerCount, work, settings.interrupt, runner);
  } else {
    std::vector<std::thread> threads;
    for (std::size_t w = 1; w < workerCount; ++w) threads.emplace_back(work, w);
    work(0);
    for (std::thread& t : threads) t.join();
  }
  return outcomes;
}

}  // namespace sdm
