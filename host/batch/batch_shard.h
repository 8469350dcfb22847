#pragma once
// Which items one process of a sharded batch fits: item i belongs to shard i mod count, so the
// shards of any count partition the list whatever order they run in.
//
// The shard comes from --shard-index/--shard-count, else from the scheduler's environment:
//   Slurm job arrays          SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT
//   Kubernetes Indexed Jobs   JOB_COMPLETION_INDEX (the count from --shard-count)
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace sdm {

struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;  // 1: not sharded
  std::string source;     // where the index came from ("--shard-index", "SLURM_ARRAY_TASK_ID", ...), for messages

  bool sharded() const { return count > 1; }
  bool holds(std::size_t item) const { return item % count == index; }
};

/// `environment` looks a variable up (std::getenv in the command, a map in tests). Throws
/// InputError for a half-given shard, an index outside [0, count) or a variable that is not a number.
Shard resolveShard(std::optional<std::size_t> index, std::optional<std::size_t> count,
                   const std::function<std::optional<std::string>(const char*)>& environment);

}  // namespace sdm
