#include "progress_sinks.h"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>

#include "core/errors.h"

namespace sdm::cli {
namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double clampFraction(double f) { return std::isfinite(f) ? std::clamp(f, 0.0, 1.0) : 0.0; }

// What both visible sinks keep per phase: when it began and what it last said. Fitter phases
// may report from a worker thread, so every call takes the lock.
class ThrottledSink : public ProgressSink {
 public:
  ThrottledSink(std::ostream& out, std::chrono::milliseconds interval) : out_(out), interval_(interval) {}

  void step(const std::string& phase, double fraction, double rate, const char* unit) override {
    const std::lock_guard lock(mutex_);
    const Clock::time_point now = Clock::now();
    Phase& p = phases_.try_emplace(phase, Phase{now, 0.0, {}, 0.0}).first->second;
    fraction = clampFraction(fraction);
    // A phase that starts over without done() (the finish relaxes in several rounds under one
    // name) restarts its clock, or the time left would count the earlier rounds.
    if (fraction < p.fraction) p.started = now;
    p.fraction = fraction;
    p.rate = std::isfinite(rate) && rate > 0.0 ? rate : 0.0;
    p.unit = unit ? unit : "";
    if (phase == lastPhase_ && now - lastShown_ < interval_) return;
    lastPhase_ = phase, lastShown_ = now;
    show(phase, fraction, p, secondsBetween(p.started, now));
  }

  void done(const std::string& phase) override {
    const std::lock_guard lock(mutex_);
    const Clock::time_point now = Clock::now();
    const auto found = phases_.find(phase);
    const Phase p = found != phases_.end() ? found->second : Phase{now, 0.0, {}, 0.0};
    if (found != phases_.end()) phases_.erase(found);  // the same phase again starts a new clock
    lastPhase_.clear();
    finish(phase, p, secondsBetween(p.started, now));
  }

 protected:
  struct Phase {
    Clock::time_point started;
    double rate = 0.0;
    std::string unit;
    double fraction = 0.0;  // the last one reported
  };
  virtual void show(const std::string& phase, double fraction, const Phase& p, double elapsed) = 0;
  virtual void finish(const std::string& phase, const Phase& p, double elapsed) = 0;
  void write(const std::string& text) {
    out_ << text;
    out_.flush();
  }

 private:
  std::ostream& out_;
  std::chrono::milliseconds interval_;
  std::mutex mutex_;
  std::map<std::string, Phase> phases_;
  std::string lastPhase_;
  Clock::time_point lastShown_{};
};

class JsonProgress final : public ThrottledSink {
 public:
  using ThrottledSink::ThrottledSink;

 private:
  static nlohmann::ordered_json line(const std::string& phase, double fraction, const Phase& p, double elapsed) {
    return {{"phase", phase}, {"fraction", fraction}, {"rate", p.rate}, {"unit", p.unit}, {"elapsed_s", elapsed}};
  }
  void show(const std::string& phase, double fraction, const Phase& p, double elapsed) override {
    write(line(phase, fraction, p, elapsed).dump() + "\n");
  }
  void finish(const std::string& phase, const Phase& p, double elapsed) override {
    nlohmann::ordered_json last = line(phase, 1.0, p, elapsed);
    last["done"] = true;
    write(last.dump() + "\n");
  }
};

// "1.23M" for 1234567: rates span from a few sweeps to millions of selections a second.
std::string shortNumber(double value) {
  char text[32];
  if (value >= 1e9) std::snprintf(text, sizeof text, "%.3gG", value / 1e9);
  else if (value >= 1e6) std::snprintf(text, sizeof text, "%.3gM", value / 1e6);
  else if (value >= 1e3) std::snprintf(text, sizeof text, "%.3gk", value / 1e3);
  else std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

std::string duration(double seconds) {
  char text[32];
  if (seconds < 60.0) std::snprintf(text, sizeof text, "%.0f s", std::ceil(seconds));
  else if (seconds < 3600.0) std::snprintf(text, sizeof text, "%d min %02d s", int(seconds) / 60, int(seconds) % 60);
  else std::snprintf(text, sizeof text, "%d h %02d min", int(seconds) / 3600, int(seconds) / 60 % 60);
  return text;
}

class TerminalProgress final : public ThrottledSink {
 public:
  using ThrottledSink::ThrottledSink;
  ~TerminalProgress() override {
    if (shown_) write("\r\033[K");
  }

 private:
  void show(const std::string& phase, double fraction, const Phase& p, double elapsed) override {
    char percent[16];
    std::snprintf(percent, sizeof percent, "%3.0f%%", 100.0 * fraction);
    std::string text = "sdm: " + phase + " " + percent;
    if (p.rate > 0.0) text += ", " + shortNumber(p.rate) + " " + (p.unit.empty() ? "" : p.unit + "/") + "s";
    // A time-left guess only once there is something to extrapolate from.
    if (fraction > 0.02 && fraction < 1.0 && elapsed > 1.0) text += ", about " + duration(elapsed * (1.0 - fraction) / fraction) + " left";
    write("\r" + text + "\033[K");  // \033[K clears what a longer earlier line left
    shown_ = true;
  }
  void finish(const std::string&, const Phase&, double) override {
    if (shown_) write("\r\033[K");  // the display disappears; the command's own summary follows
    shown_ = false;
  }
  bool shown_ = false;
};

}  // namespace

std::unique_ptr<ProgressSink> makeProgressSink(const std::string& mode, std::ostream& out, bool terminal,
                                               std::chrono::milliseconds interval) {
  if (mode == "none") return std::make_unique<SilentProgress>();
  if (mode == "json") return std::make_unique<JsonProgress>(out, interval);
  if (mode == "auto") {
    if (!terminal) return std::make_unique<SilentProgress>();
    return std::make_unique<TerminalProgress>(out, interval);
  }
  throw InputError("--progress: unknown mode '" + mode + "' (auto, json or none)");
}

std::unique_ptr<ProgressSink> makeProgressSink(const std::string& mode) {
  return makeProgressSink(mode, std::cerr, ::isatty(STDERR_FILENO) == 1);
}

}  // namespace sdm::cli
