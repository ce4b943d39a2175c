#pragma once
// What `mjnav bench` and `mjnav bench merge` share: the settings that decide a bench's episodes
// and files, and the writer of its results folder from finished episodes, so a merge of shards
// writes the same bytes as one unsharded run (docs/SCALING.md).

#include <filesystem>
#include <string>
#include <vector>

#include "benchmark/episodes.h"
#include "benchmark/split.h"
#include "benchmark/task_sampler.h"
#include "core/json_io.h"
#include "results/bench_outputs.h"

namespace mjnav::results {

struct BenchSettings {
  std::string data, split, suite = "cross-scene", stop = "on", tasks_file, scene_dir;
  std::string goal_heading = "strict";  ///< the goal region's heading test (benchmark::HeadingTest)
  benchmark::SamplerParams sampler;
  benchmark::EpisodeSettings episodes;
  int threshold_steps = 40;
  int maps = 5;

  /// Copies the flags that several parts read into the episode and sampler settings.
  void Resolve();
  /// The full-budget episodes of the distance-threshold curve: stop off, threshold_steps.
  benchmark::EpisodeSettings FullBudgetEpisodes() const;
};

/// The settings as shard.json keeps them (data and split as absolute paths, so a merge run
/// elsewhere finds them); ReadBenchSettings reads them back, naming the field on error.
Json BenchSettingsJson(const BenchSettings& s);
BenchSettings ReadBenchSettings(const JsonField& j);

/// One --agent: its flag text and what its runs (training seeds) gave.
struct BenchAgent {
  std::string label;
  results::AgentEpisodes outcome;
};

/// The suite's name in titles; `detail` adds what its groups are.
std::string SuiteTitle(const std::string& suite, bool detail);

/// results.json, scores.json, table.md/.html/.tex/.csv, the curves and the maps of a finished
/// bench in `out`; returns table.md's text.
std::string WriteBenchResults(const std::filesystem::path& out, const BenchSettings& s,
                              const benchmark::SplitScenes& scenes, const std::vector<benchmark::Task>& tasks,
                              std::vector<BenchAgent> agents);

/// The run record kept beside results.json (which stays the same bytes on any machine):
/// software, command, seed, split and dataset hashes, machine, wall time.
Json BenchRunInfo(const BenchSettings& s, const std::string& command, const benchmark::SplitScenes& scenes,
                  double wall_s);

}  // namespace mjnav::results
