#pragma once
// Where a long computation's progress goes: a line redrawn in place on a terminal, JSON lines
// for a program watching sdm, or nowhere. A sink is an object passed to whatever reports (the
// fitter, and set-up steps such as reading a large mesh or building indexes): no globals.
#include <chrono>
#include <iosfwd>
#include <memory>
#include <string>

#include "core/progress.h"

namespace sdm::cli {

/// `mode` is what --progress says:
///   auto  a one-line display on stderr (phase, percent, rate, time left), redrawn in place at
///         most ~10 times a second and cleared when the phase ends; nothing when stderr is not a
///         terminal, so logs and pipes stay clean.
///   json  one JSON object per line on stderr,
///         {"phase":..,"fraction":..,"rate":..,"unit":..,"elapsed_s":..}, at most ~10 a second,
///         and always a last line with fraction 1.0 (and "done":true) when a phase ends.
///   none  nothing.
/// Throws InputError for another mode.
std::unique_ptr<ProgressSink> makeProgressSink(const std::string& mode);

/// The same on any stream, with `terminal` saying whether it is one and `interval` the least
/// time between two lines of a phase (for tests and for callers with their own stream).
std::unique_ptr<ProgressSink> makeProgressSink(const std::string& mode, std::ostream& out, bool terminal,
                                               std::chrono::milliseconds interval = std::chrono::milliseconds(100));

}  // namespace sdm::cli
