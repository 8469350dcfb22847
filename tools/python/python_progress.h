#pragma once
// The progress of a fit called from Python: the events `--progress json` prints, handed to a
// Python callable as dicts, and a check for Ctrl-C. The fit runs without the interpreter's lock;
// this sink takes it only to call the callable and to ask whether a signal is pending, and throws
// (py::error_already_set: KeyboardInterrupt, or whatever the callable raised) to stop the fit.
#include <pybind11/pybind11.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/progress.h"

namespace sdm::python {

namespace py = pybind11;

class PythonProgress final : public ProgressSink {
 public:
  /// `callback`: a callable taking one dict, or None. Made on the thread that runs the fit, the
  /// only one that may run Python's signal handlers.
  explicit PythonProgress(py::object callback);
  ~PythonProgress() override;

  void step(const std::string& phase, double fraction, double rate, const char* unit) override;
  void done(const std::string& phase) override;

 private:
  // Hands the JSON lines the inner sink wrote to the callback, then checks for a signal.
  void deliver(bool checkNow);

  py::object callback_;
  std::ostringstream lines_;
  std::unique_ptr<ProgressSink> json_;  // --progress json's sink, writing into lines_
  std::mutex mutex_;
  std::thread::id caller_;
  std::chrono::steady_clock::time_point lastCheck_;
};

}  // namespace sdm::python
