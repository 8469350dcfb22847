#pragma once
// What decides an item's result, as one hash: a rerun keeps an item whose report carries the same
// key and fits it again when anything in it changed (sdm's version, the template's or the
// target's bytes, the feature file, any fit option, the seed). A glTF's external buffers and an
// OBJ's material files are not part of it: they do not move a fit.
#include <nlohmann/json.hpp>

#include <string>

namespace sdm {

struct BatchItem;

/// 16 hex digits (XXH3, 64 bits). `fitSettings` holds every option that moves a fit (the seed
/// excepted: the item's own or the batch's is `seed`). Throws InputError when a file cannot be read.
std::string batchItemKey(const std::string& templateInput, const BatchItem& item, std::uint64_t seed,
                         const nlohmann::json& fitSettings);

}  // namespace sdm
