#include "python_progress.h"

#include <string>
#include <vector>

#include "core/tuning.h"
#include "progress_sinks.h"

namespace sdm::python {

PythonProgress::PythonProgress(py::object callback)
    : callback_(std::move(callback)), caller_(std::this_thread::get_id()), lastCheck_(std::chrono::steady_clock::now()) {
  if (!callback_.is_none()) json_ = cli::makeProgressSink("json", lines_, false);
}

PythonProgress::~PythonProgress() {
  // The callable is a Python object: it is let go with the lock held.
  py::gil_scoped_acquire gil;
  callback_ = py::object();
}

void PythonProgress::step(const std::string& phase, double fraction, double rate, const char* unit) {
  {
    const std::lock_guard lock(mutex_);
    if (json_) json_->step(phase, fraction, rate, unit);
  }
  deliver(false);
}

void PythonProgress::done(const std::string& phase) {
  {
    const std::lock_guard lock(mutex_);
    if (json_) json_->done(phase);
  }
  deliver(true);
}

void PythonProgress::deliver(bool checkNow) {
  std::vector<std::string> events;
  bool check = false;
  {
    const std::lock_guard lock(mutex_);
    std::istringstream text(lines_.str());
    lines_.str({});
    for (std::string line; std::getline(text, line);) events.push_back(std::move(line));
    // Signals are handled on the main thread only, and so asked about on the fit's own thread.
    const auto now = std::chrono::steady_clock::now();
    if (std::this_thread::get_id() == caller_ &&
        (checkNow || std::chrono::duration<double>(now - lastCheck_).count() >= tuning::kPythonInterruptCheckSeconds)) {
      check = true;
      lastCheck_ = now;
    }
  }
  if (events.empty() && !check) return;
  py::gil_scoped_acquire gil;
  if (!events.empty()) {
    const py::object loads = py::module_::import("json").attr("loads");
    for (const std::string& line : events) callback_(loads(line));
  }
  if (check && PyErr_CheckSignals() != 0) throw py::error_already_set();
}

}  // namespace sdm::python
