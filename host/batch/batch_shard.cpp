#include "batch/batch_shard.h"

#include <charconv>

#include "core/errors.h"

namespace sdm {
namespace {

std::size_t numberFrom(const std::string& text, const std::string& name) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty())
    throw InputError(name + "='" + text + "' is not a whole number");
  return value;
}

}  // namespace

Shard resolveShard(std::optional<std::size_t> index, std::optional<std::size_t> count,
                   const std::function<std::optional<std::string>(const char*)>& environment) {
  Shard shard;
  if (index) {
    if (!count) throw InputError("--shard-index needs --shard-count");
    shard.index = *index, shard.count = *count, shard.source = "--shard-index";
  } else if (const auto task = environment("SLURM_ARRAY_TASK_ID")) {
    const std::size_t id = numberFrom(*task, "SLURM_ARRAY_TASK_ID");
    const auto min = environment("SLURM_ARRAY_TASK_MIN");
    const std::size_t first = min ? numberFrom(*min, "SLURM_ARRAY_TASK_MIN") : 0;
    if (id < first) throw InputError("SLURM_ARRAY_TASK_ID=" + *task + " is below SLURM_ARRAY_TASK_MIN=" + *min);
    shard.index = id - first, shard.source = "SLURM_ARRAY_TASK_ID";
    if (count) shard.count = *count;
    else if (const auto total = environment("SLURM_ARRAY_TASK_COUNT")) shard.count = numberFrom(*total, "SLURM_ARRAY_TASK_COUNT");
    else throw InputError("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not: give --shard-count");
  } else if (const auto completion = environment("JOB_COMPLETION_INDEX")) {
    shard.index = numberFrom(*completion, "JOB_COMPLETION_INDEX"), shard.source = "JOB_COMPLETION_INDEX";
    if (!count) throw InputError("JOB_COMPLETION_INDEX is set: give --shard-count (the Indexed Job's completions)");
    shard.count = *count;
  } else if (count) {
    throw InputError("--shard-count needs --shard-index (or SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX)");
  }
  if (shard.count == 0) throw InputError("the shard count must be at least 1");
  if (shard.index >= shard.count)
    throw InputError(shard.source + " gives shard " + std::to_string(shard.index) + ", but there are only " +
                     std::to_string(shard.count) + " (0 to " + std::to_string(shard.count - 1) + ")");
  return shard;
}

}  // namespace sdm
