#pragma once
// shard.json: what `mjnav bench --shard I/N` leaves instead of tables: its settings, the
// fingerprints of its inputs and agents, and its episodes as records that read back bit for bit.
// `mjnav bench merge` joins the N shards into the files of one unsharded run (docs/SCALING.md).

#include <filesystem>
#include <string>
#include <vector>

#include "results/bench_folder.h"
#include "core/shard.h"

namespace mjnav::results {

inline constexpr const char* kBenchShardFile = "shard.json";

/// A fingerprint of a learned agent's run folder (its checkpoint files), "" for random and
/// oracle: shards of one merge must have run the same weights.
std::string RunFingerprint(const std::string& run);

/// The content hash of DIR/tasks.json (the whole suite, the same in every shard); fails naming
/// the file when there is none.
std::string ShardTasksHash(const std::filesystem::path& dir);

/// The shard's record; `tasks_hash` is ShardTasksHash of its folder.
Json BenchShardJson(const Shard& shard, const BenchSettings& s, const std::string& tasks_hash,
                    const benchmark::SplitScenes& scenes, const std::vector<BenchAgent>& agents,
                    const std::vector<size_t>& task_indices, const std::string& command, double wall_s);

struct BenchShardRecord {
  std::filesystem::path dir;
  Shard shard;
  Json root;  ///< shard.json as read
  BenchSettings settings;  ///< its settings, read and checked
};

/// Reads DIR/shard.json's header (shard, format); the error names the file and the field.
BenchShardRecord ReadBenchShard(const std::filesystem::path& dir);

/// The episodes of agent `a`, run `r` of a shard, placed at their tasks' positions in `episodes`
/// (sized to the suite); `full_budget` selects the threshold curve's episodes. Every episode is
/// replayed from its actions on the scenes under `settings` (those of its part): a record that
/// its actions do not give (forged successes, states off the graph's transitions, more actions
/// than max_steps) fails naming the episode and the field. `goals` caches the replays' goal
/// regions and distances for one `settings`.
void ReadShardEpisodes(const BenchShardRecord& shard, size_t a, size_t r, bool full_budget,
                       const std::vector<benchmark::Task>& tasks, const benchmark::SplitScenes& scenes,
                       const benchmark::EpisodeSettings& settings, benchmark::TaskGoalsCache& goals,
                       std::vector<benchmark::EpisodeResult>& episodes, std::vector<char>& filled);

}  // namespace mjnav::results
