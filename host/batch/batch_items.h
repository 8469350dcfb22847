#pragma once
// What a batch fits: one item per target, from the command line or from a manifest (CSV or JSON).
//
// A manifest names, per item, its target and optionally its output name, feature file and seed:
//   CSV   a header row with `target` and any of `name`, `features`, `seed`, then one row per item;
//   JSON  {"items": [{"target": ..., "name": ..., "features": ..., "seed": ...}, ...]} or the bare list.
// Relative paths are relative to the manifest's folder. An item's name is its output's stem
// (DIR/NAME.glb and DIR/NAME.json); by default the target's file name without its extension.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sdm {

struct BatchItem {
  std::size_t index = 0;  // position in the list: shards partition by it
  std::string name;
  std::string target;    // a path (as the fit opens it) or a primitive spec
  std::string features;  // a feature file, or empty
  std::optional<std::uint64_t> seed;  // else the batch's --seed
  // As the list gives them, for the summary: the same whatever folder the manifest is read from.
  std::string listedTarget, listedFeatures;
};

/// Throws InputError naming the manifest, the row and what is wrong (unknown column, missing
/// target, bad seed, malformed CSV or JSON).
std::vector<BatchItem> readManifest(const std::string& path);

/// One item per target, named after it.
std::vector<BatchItem> itemsFromTargets(std::span<const std::string> targets);

/// Throws InputError unless every name is a plain file name ([A-Za-z0-9._+-], not starting with
/// a dot), none is the summary's ("summary", "summary.*") and no two items share one (their
/// outputs would overwrite each other).
void checkItemNames(std::span<const BatchItem> items, const std::string& where);

}  // namespace sdm
