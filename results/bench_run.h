#pragma once
// One `mjnav bench`: agents on a task suite of a split's scenes, every agent built (its
// checkpoints loaded and checked) before anything is written; results.json, tasks.json, the
// tables, curves and trajectory maps (results/bench_folder.h), or with a shard I/N every N-th
// task and shard.json for `mjnav bench merge` (results/bench_shard.h).

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "benchmark/policy.h"
#include "benchmark/split.h"
#include "core/json_io.h"
#include "core/shard.h"
#include "results/bench_folder.h"

namespace mjnav::results {

/// One --agent: its flag text, its runs (training seeds; {""} for an agent without one) and how
/// to build its policy for a run on the bench's scenes (agent/policy_factory.h).
struct BenchAgentSource {
  std::string label;
  std::vector<std::string> runs;
  std::function<std::unique_ptr<benchmark::Policy>(const std::string& run, const benchmark::SplitScenes& scenes)> make;
};

struct BenchRunOptions {
  BenchSettings s;
  std::string out;       ///< the results folder (or the shard's)
  Shard shard;           ///< which tasks this process runs
  std::string command;   ///< as typed, for run_info.json
  bool suite_given = false;  ///< --suite was given (it must then agree with --tasks)
  bool force = false;        ///< replace an earlier bench's files in `out`
  Json models = Json::array();  ///< run_info.json's "models": TorchScript files by digest
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

/// The episodes a bench runs: the split, the suite's scenes (metadata, and the views when
/// `with_views`) and its tasks, from --tasks or sampled. Resolves `s`; with --tasks the suite is
/// the file's (`suite_given`: --suite was given too, and must agree).
struct BenchSuite {
  benchmark::Split split;
  benchmark::SplitScenes scenes;
  std::vector<benchmark::Task> tasks;
};
BenchSuite LoadBenchSuite(BenchSettings& s, bool suite_given, bool with_views = false);

void RunBench(BenchRunOptions options, const std::vector<BenchAgentSource>& agents);

}  // namespace mjnav::results
