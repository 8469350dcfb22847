// sdm.batch: what `sdm batch` runs (batch_run.h), with the arguments from Python, the summary
// returned as a dict and each finished item handed to a callable.
#include <pybind11/pybind11.h>

#include <exception>
#include <mutex>

#include "batch_run.h"
#include "core/tuning.h"
#include "bindings.h"
#include "fit_inputs.h"
#include "mesh_arrays.h"
#include "python_json.h"

namespace sdm::python {
namespace {

// The CLI flags sdm.batch has no use for: its progress is a callable. (Its output folder is
// output_dir, refused as `output`.)
const std::vector<std::string> kNotOptions = {"progress", "help"};

std::vector<std::string> targetPaths(py::handle targets) {
  std::vector<std::string> paths;
  if (targets.is_none()) return paths;
  if (py::isinstance<py::str>(targets) || py::isinstance<py::bytes>(targets) || !py::isinstance<py::sequence>(targets))
    throw py::type_error("targets: expected a list of paths or primitive specs");
  for (py::handle target : targets) paths.push_back(pathText(target));
  return paths;
}

// Hands each finished item to `callback` (from the worker that finished it, the lock taken).
// The first exception it raises is kept and raised once the run is over: the items go on, and
// their files and the summary are written as the CLI writes them.
class BatchProgress {
 public:
  explicit BatchProgress(py::object callback) : callback_(std::move(callback)) {}
  ~BatchProgress() {
    py::gil_scoped_acquire gil;
    callback_ = py::object();
  }

  BatchListener listener() {
    if (callback_.is_none()) return {};
    return [this](const BatchCounts& counts, const ItemOutcome* item) {
      const std::lock_guard lock(mutex_);
      if (error_) return;
      py::gil_scoped_acquire gil;
      try {
        callback_(fromJson(cli::batchProgressJson(counts, item)));
      } catch (py::error_already_set&) {
        error_ = std::current_exception();
      }
    };
  }

  void rethrow() {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  py::object callback_;
  std::mutex mutex_;
  std::exception_ptr error_;
};

py::object batch(py::handle templateArg, py::handle targets, py::object manifest, py::object outputDir, py::object jobs,
                 py::object itemTimeout, py::object shardIndex, py::object shardCount, py::object format, py::object seed,
                 py::object progress, py::kwargs kwargs) {
  if (py::isinstance<PyMesh>(templateArg)) throw py::type_error("template: expected a path or a primitive spec (a batch reads it once from there)");
  if (!progress.is_none() && !PyCallable_Check(progress.ptr())) throw py::type_error("progress: expected a callable or None");
  for (const auto& [key, value] : kwargs)
    if (std::string(py::str(key)) == "output") throw py::type_error("batch() got an unexpected keyword argument 'output' (use output_dir)");
  cli::BatchRequest request;
  CLI::App app{"sdm batch", "sdm batch"};
  cli::addBatchOptions(&app, request);
  cli::addFitFlags(&app, request.flags, "progress: given to batch() as a callable");
  py::dict options = py::dict(kwargs);
  options["output"] = outputDir.is_none() ? outputDir : py::str(pathText(outputDir));
  options["manifest"] = manifest.is_none() ? manifest : py::str(pathText(manifest));
  options["jobs"] = jobs, options["item_timeout"] = itemTimeout, options["shard_index"] = shardIndex;
  options["shard_count"] = shardCount, options["format"] = format, options["seed"] = seed;
  parseCliOptions(app, options, kNotOptions, "batch");
  request.templateInput = pathText(templateArg);
  request.targets = targetPaths(targets);
  // Ctrl-C: Python's signal handlers run on this thread, which waits while the workers fit.
  request.interrupt.check = [] {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
  request.interrupt.periodSeconds = tuning::kPythonInterruptCheckSeconds;

  BatchProgress sink(progress);
  const BatchListener listener = sink.listener();
  cli::BatchRun run;
  {
    py::gil_scoped_release released;
    run = cli::runBatchRequest(request, listener);
  }
  sink.rethrow();
  return fromJson(run.summary);
}

}  // namespace

void bindBatch(py::module_& m) {
  using namespace pybind11::literals;
  m.def("batch", &batch, "template"_a, "targets"_a = py::none(), py::kw_only(), "manifest"_a = py::none(), "output_dir"_a,
        "jobs"_a = 0, "item_timeout"_a = 0.0, "shard_index"_a = py::none(), "shard_count"_a = py::none(), "format"_a = "glb",
        "seed"_a = py::none(), "progress"_a = py::none(),
        "Fit `template` onto many targets, as `sdm batch` does: the same files in output_dir (NAME.FORMAT and\n"
        "NAME.json per item, summary.json, summary.txt), resumable and shardable. Returns the summary as a dict.\n\n"
        "template: a path or a primitive spec. targets: a list of paths or specs, or manifest: a CSV or JSON list.\n"
        "progress: a callable taking one dict per finished item (what `--progress json` prints); an exception it\n"
        "raises is raised once the run is over. Ctrl-C stops the running fits at their next check and raises\n"
        "KeyboardInterrupt: the finished items stay on disk, and a rerun fits the rest. **options: the CLI's fit options in snake_case.");
}

}  // namespace sdm::python
