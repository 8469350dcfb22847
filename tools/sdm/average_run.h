#pragma once
// What `sdm average` computes from its fits, shared with the Python module's sdm.average so that
// both check the same options, make the same mean and report the same figures: the --align and
// --modes options, the mode count's check, the average with its mean mesh, and the report.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "average_inputs.h"
#include "mesh/mesh.h"
#include "shape/shape_average.h"

namespace sdm::cli {

/// Registers --align (none, rigid or similarity) and --modes on `command`.
void addAverageOptions(CLI::App* command, std::string& align, std::size_t& modes);

/// Throws InputError unless exactly one of the fits (FIT...) and a manifest is given.
void checkFitsOrManifest(bool fitsGiven, bool manifestGiven);

/// Throws InputError (the --modes message) when `modes` is more than fits - 1.
void checkModeCount(std::size_t modes, std::size_t fits);

struct AverageRun {
  ShapeAverage average;
  Mesh mean;  // the first fit's content on the mean's positions, the modes as morph targets
  std::size_t points = 0;  // distinct points averaged: the vertices, a glTF's seam copies counted once
};

/// Averages fits read by readFits with the alignment `align` names, keeping `modes` modes.
AverageRun averageFits(AverageInputs fits, const std::string& align, std::size_t modes);

/// What --report writes, but the time and memory: `output` is the mean's file (or null),
/// `labels` the fits' names, `modesWritten` whether the file carries the modes.
nlohmann::json averageReport(const nlohmann::json& output, const std::string& align,
                             const std::vector<std::string>& labels, const AverageRun& run, bool modesWritten);

}  // namespace sdm::cli
