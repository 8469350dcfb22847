#pragma once
// A batch's summary: summary.json (every item's status with its output file, relative to the
// folder, and quality figures, or its error: only what the inputs and seeds fix, so that the same
// items give the same bytes however they were run or sharded) and summary.txt (the same as a
// table, with each item's time from its report).
//
// A shard writes summary.shard-I-of-N.json; `sdm batch --summarize DIR` merges the shards of a
// folder into summary.json and summary.txt once every shard has written its own.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <span>
#include <string>

#include "batch/batch_runner.h"

namespace sdm {

/// The summary of one run: its shard's items, in order.
nlohmann::json batchSummary(const std::string& templateInput, std::span<const ItemOutcome> outcomes, const Shard& shard,
                            std::size_t totalItems);

/// summary.json, or summary.shard-I-of-N.json for a shard.
std::filesystem::path summaryPath(const std::filesystem::path& dir, const Shard& shard);

/// The table: one row per item (name, status, flipped, crossing, coverage, p95, max, seconds,
/// and the error of a failed item), then the counts. Times come from the items' reports in `dir`.
std::string summaryTable(const nlohmann::json& summary, const std::filesystem::path& dir);

struct MergedSummary {
  nlohmann::json summary;              // as an unsharded run writes it
  std::vector<std::size_t> missing;    // shards that have not written their summary yet
};

/// Reads every summary.shard-*-of-N.json in `dir`. Throws InputError when there is none, when the
/// shards disagree (counts, template) or when one is malformed.
MergedSummary mergeShardSummaries(const std::filesystem::path& dir);

/// Writes `summary` as summary.json and its table as summary.txt (shard names for a shard),
/// each atomically.
void writeSummary(const nlohmann::json& summary, const std::filesystem::path& dir, const Shard& shard);

}  // namespace sdm
