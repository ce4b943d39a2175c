#pragma once
// Shards of a job that many machines split without talking to each other (Slurm job arrays):
// shard I of N takes the items whose position is I modulo N. Given as --shard I/N, or, when the
// flag is absent, taken from Slurm's array variables (docs/SCALING.md).

#include <string>
#include <vector>

#include "core/environment.h"

namespace mjnav {

struct Shard {
  int index = 0;  ///< I, 0-based
  int count = 1;  ///< N >= 1
  std::string source = "none";  ///< where it came from: "--shard", "SLURM_ARRAY_TASK_ID" or "none"

  bool Mine(long long position) const { return position % count == index; }
  /// The positions below `n` that are this shard's: I, I+N, ...
  std::vector<size_t> Positions(size_t n) const;
  bool Whole() const { return count == 1; }
  std::string ToString() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// "I/N" with 0 <= I < N, e.g. "0/4"; `flag` names the option in the error.
Shard ParseShard(const std::string& text, const std::string& flag = "--shard");

/// The environment variables a Slurm array task sees (SLURM_ARRAY_TASK_ID, _MIN, _MAX, _COUNT,
/// _STEP), or whatever subset of them is set.
Environment SlurmArrayEnvironment();

/// --shard when given (`text` non-empty), else the Slurm array task's place in its array:
/// I = (ID - MIN) / STEP, N = COUNT (or (MAX - MIN) / STEP + 1), else 0/1. An array with gaps
/// (--array=1,4,9) has no such place and is refused, as are inconsistent variables.
Shard ResolveShard(const std::string& text, const Environment& env, const std::string& flag = "--shard");

}  // namespace mjnav
