#pragma once
// The goal of a task as the bench scores it: the states of its goal region and the distances
// to it (the L of SPL), computed once however many tasks share a goal. RunEpisodes, the replay
// check of `bench merge` and the Python environment (benchmark/nav_env.h) all use these.

#include <map>
#include <tuple>
#include <vector>

#include "benchmark/episodes.h"
#include "dataset/dataset.h"

namespace mjnav::benchmark {

/// Distances to one goal (a target view, or a semantic goal's region), shared by its tasks.
struct TargetDistances {
  std::vector<double> geodesic;  ///< per node, m
  std::vector<int> actions;      ///< per state
};

class TaskGoals {
 public:
  TaskGoals(const std::vector<const dataset::Dataset*>& scenes, const EpisodeSettings& settings);

  /// L of the task's SPL: to its target view, or for a semantic goal to the nearest state of
  /// its goal region (metres to the nearest of the region's locations).
  const TargetDistances& Distances(const Task& t);
  /// Per state, 1 inside the task's goal region: of its target view (settings.region), or of its
  /// semantic label (then the same for every task of that label in the scene).
  const std::vector<char>& Region(const Task& t);

 private:
  // Copies, not references: a ReplayDifference cache outlives the vector and settings of the
  // call that made it (bench merge builds the scene pointers anew for every shard).
  using GoalKey = std::tuple<int, int, int>;  // (scene, label, target or -1 for a label)
  static GoalKey Key(const Task& t) { return {t.scene, t.goal_label, t.goal_label >= 0 ? -1 : t.target}; }
  std::vector<const dataset::Dataset*> scenes_;
  EpisodeSettings settings_;
  std::map<GoalKey, TargetDistances> distances_;
  std::map<GoalKey, std::vector<char>> regions_;
};

}  // namespace mjnav::benchmark
