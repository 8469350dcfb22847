#pragma once
// The options `sdm fit` and `sdm batch` share: everything that decides how a fit runs. Each
// command adds its own inputs and outputs around them.
#include <CLI/CLI.hpp>

#include <string>

#include "pipeline/fit_job.h"

namespace sdm::cli {

struct FitFlags {
  FitOptions options;
  float primitiveFraction = tuning::kPrimitiveScale;
  std::string method = "sdm", density = "auto", placement = "auto";
  std::string backend = "auto", device;
  std::string progress = "auto";
};

/// Registers the shared options on `command`, writing into `flags`.
void addFitFlags(CLI::App* command, FitFlags& flags);

/// The parsed choices (method, density, placement) in a request; throws InputError for an
/// unknown one or a combination that does not exist (--density feature without --method sdm).
void applyFitFlags(const FitFlags& flags, FitRequest& request);

/// The worker threads the options ask for (0: every core).
int fitThreads(const FitFlags& flags);

}  // namespace sdm::cli
