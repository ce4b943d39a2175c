#pragma once
// Batched episodes on datasets' graphs (DESIGN.md section 6): at most `max_steps` actions; the
// goal region (`region`: within 1 m and 90 degrees of the target view by default). With
// stop on, success iff `stop` is issued inside the goal region (a stop outside ends the episode
// as a failure); with stop off, success on entering it. A move that collides is replaced by the
// policy's next preferred action (collisions are counted). A semantic goal (a category label)
// is reached within `semantic_steps` actions of any target view of an object of the category.

#include <memory>
#include <string>
#include <vector>

#include "benchmark/policy.h"
#include "benchmark/scene_graph.h"
#include "core/progress.h"
#include "core/rng.h"
#include "dataset/dataset.h"

namespace mjnav::benchmark {

struct EpisodeSettings {
  int max_steps = 100;
  GoalRegion region;  ///< of view goals
  bool stop = true;
  int semantic_steps = 5;    ///< semantic goals: the goal region is this many actions from a view
  bool full_budget = false;  ///< never end early: every episode runs max_steps moves (for curves)
  uint64_t seed = 0;  ///< drives stochastic policies (the suite's task i uses ChildRng(seed, i))
};

struct Task {
  int scene = 0;
  int start = 0;
  int target = 0;       ///< target view; for a semantic goal the view of the category nearest the start
  std::string group;    ///< category or distance bin
  int goal_label = -1;  ///< semantic goal: index into SemanticCategories(); -1 for a view goal
};

struct EpisodeResult {
  Task task;
  std::vector<int> actions;  ///< actions taken (after collision fallback)
  std::vector<int> states;   ///< start, then the state after every action
  bool success = false;
  bool stopped = false;      ///< ended by `stop` (inside the goal region or not)
  bool reached = false;      ///< some state it visited, the start included, is in the goal region
  int collisions = 0;        ///< preferred moves that collided
  double path_m = 0;         ///< metres travelled
  /// L of SPL. View goal: metres to the target position, and fewest actions to the target view.
  /// Semantic goal: metres and fewest actions to the nearest state of the goal region (as
  /// Habitat's ObjectNav measures to the nearest view point), so an early success is not 1.
  double geodesic_m = 0;
  int shortest_actions = 0;
};

/// What ReplayDifference computes once per target and goal region, kept between calls.
class TaskGoals;
struct TaskGoalsCache {
  std::shared_ptr<TaskGoals> goals;
};

/// "" when `recorded` is what its task and actions give on `scenes` under `settings` (as
/// RunEpisodes computes it: the states, success, stop, reached, path, geodesic and fewest
/// actions; no action after the end, no move that collides, no stop where stop is off unless
/// every move collides, collisions at most 6 per action), else the first difference, for a
/// message ("success: true, its actions give the other"). `bench merge` checks every episode
/// of a shard with it instead of trusting the record. `cache` must serve one `scenes` and
/// `settings` only.
std::string ReplayDifference(const std::vector<const dataset::Dataset*>& scenes, const EpisodeResult& recorded,
                             const EpisodeSettings& settings, TaskGoalsCache& cache);

/// The states of a semantic goal's region: within `semantic_steps` actions of a view of the
/// category SemanticCategories()[label].
std::vector<char> SemanticGoalRegion(const dataset::Dataset& data, int label, int semantic_steps);

/// Fails unless `p` (7 values) are finite, non-negative and not all 0, as a policy's answer must
/// be: "<who>probability v of action a for <which> is not a finite non-negative number" or
/// "<who>the probabilities for <which> are all 0" (`who` e.g. "policy 'x': ", `which` "query 3").
void CheckActionProbabilities(const float* p, const std::string& who, const std::string& which);

/// Preference order of the 7 actions from a policy's probabilities: most probable first for a
/// deterministic policy; for a stochastic one, a draw without replacement weighted by them.
/// With stop off, `stop` is never chosen.
std::vector<int> PreferenceOrder(const ActionProbabilities& p, bool stochastic, bool allow_stop, Rng& rng);

/// Runs every task to its end, all active episodes batched into one policy call per step;
/// `progress`, when given, counts steps (of max_steps) and notes the episodes done.
/// `numbers` (a shard's tasks): each task's position in the whole suite, which picks its
/// episode's random stream, so a shard's episodes are those of the unsharded run; empty: 0, 1, ...
std::vector<EpisodeResult> RunEpisodes(const std::vector<const dataset::Dataset*>& scenes,
                                       const std::vector<Task>& tasks, Policy& policy,
                                       const EpisodeSettings& settings, ProgressBar* progress = nullptr,
                                       const std::vector<size_t>& numbers = {});

}  // namespace mjnav::benchmark
