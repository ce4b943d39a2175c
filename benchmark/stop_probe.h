#pragma once
// The stop probe (docs/PROTOCOL.md, "Learning to stop"): does an agent know it has arrived?
// For each goal, every state that can reach it is given to the policy as an episode's first
// step; the probe counts where stop is its first choice, inside and outside the goal region,
// and ranks the states by the policy's stop score (ROC AUC). No episodes are run.

#include <cstdint>
#include <string>
#include <vector>

#include "benchmark/policy.h"
#include "benchmark/scene_graph.h"
#include "benchmark/split.h"
#include "dataset/dataset.h"

namespace mjnav::benchmark {

struct StopProbeGoal {
  int scene = 0;   ///< index into the datasets the policy was given
  int target = 0;  ///< target state
};

struct StopProbeOptions {
  GoalRegion region;
  /// Only states within this many actions of the target (0: every state that reaches it):
  /// the states an episode of the suite passes through.
  int max_actions = 0;
  int batch = 512;
};

struct StopProbeResult {
  int64_t states = 0;        ///< (state, goal) pairs probed
  int64_t in_region = 0;     ///< of them inside the goal region
  int64_t stops = 0;         ///< where stop was the first choice
  int64_t stops_inside = 0;  ///< of those inside the region
  double auc = 0.5;          ///< ROC AUC of the stop score against "inside"
  double recall() const { return in_region ? double(stops_inside) / double(in_region) : 0.0; }
  double precision() const { return stops ? double(stops_inside) / double(stops) : 0.0; }
  double base_rate() const { return states ? double(in_region) / double(states) : 0.0; }
};

/// The goals to probe in `scenes` (loaded from `split`, whose file is `split_file`): `targets`
/// "trained", the split's training targets (the memorisation case); "novel", `per_scene` other
/// target views of each scene; "test", `per_scene` target views (of the test scenes). The
/// drawn views are seeded by `seed`. Fails naming the split file when there are none.
std::vector<StopProbeGoal> ProbeGoals(const Split& split, const std::string& split_file, const SplitScenes& scenes,
                                      const std::string& targets, int per_scene, uint64_t seed);

/// Probes `policy` (given `datasets` in this order) on `goals`; "first choice" is the policy's
/// most probable action (stochastic policies too: the probe looks at intentions, not draws).
StopProbeResult ProbeStop(Policy& policy, const std::vector<const dataset::Dataset*>& datasets,
                          const std::vector<StopProbeGoal>& goals, const StopProbeOptions& options);

/// ROC AUC of `scores` for `labels` (1 = positive; ties count a half); 0.5 when a class is empty.
double RocAuc(const std::vector<float>& scores, const std::vector<uint8_t>& labels);

}  // namespace mjnav::benchmark
