#pragma once
// The options `sdm fit` and `sdm batch` share: everything that decides how a fit runs. Each
// command adds its own inputs and outputs around them.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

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

/// Registers the shared options on `command`, writing into `flags`; `progressHelp` says what
/// --progress shows for this command.
void addFitFlags(CLI::App* command, FitFlags& flags, const std::string& progressHelp);

/// The parsed choices (method, density, placement) in a request; throws InputError for an
/// unknown one or a combination that does not exist (--density feature without --method sdm).
void applyFitFlags(const FitFlags& flags, FitRequest& request);

/// Every choice that moves a fit's result, the seed, threads and progress excepted (they do not
/// move it, or an item sets its own): what a batch item's key hashes.
nlohmann::json fitSettingsJson(const FitFlags& flags);

/// The worker threads the options ask for (0: every core).
int fitThreads(const FitFlags& flags);

}  // namespace sdm::cli
