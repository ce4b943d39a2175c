#pragma once
// Training samples as in the paper (section 3): for each training target view g and each state
// s that can reach it, the K views at s's node from s's heading, the set of optimal actions
// (every first action of a shortest action sequence to g; `stop` at g, or with the goal-region
// label anywhere in the benchmark's goal region of g, where stopping succeeds), the true next
// front view for each optimal action, and the previous action on a shortest path into s.
// No torch here: samples are indices into the scene's states.

#include <array>
#include <cstdint>
#include <vector>

#include "benchmark/optimal_moves.h"
#include "benchmark/scene_graph.h"
#include "core/nav_graph.h"
#include "core/rng.h"
#include "dataset/dataset.h"
#include "dataset/node_views.h"

namespace mjnav::agent {

struct TrainingSample {
  int scene = 0;    ///< index of the scene in the caller's list
  int state = 0;    ///< current state s
  int target = 0;   ///< target state g; -1 for a label goal
  int label = -1;   ///< label goal: index into the caller's categories
  uint8_t optimal = 0;  ///< bit a set when action a is optimal (multi-hot label)
  std::array<int, kNumActions> next_view{};  ///< state whose front view follows action a; -1 if a is not optimal
  int prev_action = -1;  ///< previous action on a shortest path into s, -1 at an episode start

  bool IsOptimal(int action) const { return (optimal >> action) & 1; }
};

// The K views at a state (dataset/node_views.h) and the moves one action closer to a goal
// (benchmark/optimal_moves.h), by the names the agents use.
using dataset::CheckModelViews;
using dataset::NodeViews;
using benchmark::MovesCloser;

/// NodeViews of every state, one after another (state s's K views at s * k), each plus `offset`
/// (the scene's first row in a table of several scenes' states).
std::vector<int64_t> AllNodeViews(const dataset::Dataset& data, int k, int64_t offset = 0);

struct SampleOptions {
  double start_fraction = 0.2;  ///< share of samples with no previous action (episode starts)
  /// Where `stop` is the label: at the target view only (the paper's, a 1-in-hundreds class),
  /// or in its whole goal region (`stop_region`, the benchmark's
  /// defaults), where stopping is what succeeds.
  bool stop_in_goal_region = true;
  benchmark::GoalRegion stop_region;
};

/// The multi-hot optimal actions at `state` towards `target`, given `steps` (fewest actions
/// from every state to `target`, benchmark::ActionsTo): `stop` at the target (with the
/// goal-region label: anywhere in its goal region), else every move one action closer.
/// `next_view`, when given, receives each optimal action's next state (-1 for the others).
uint8_t OptimalActions(const dataset::Dataset& data, const std::vector<int>& steps, int state, int target,
                       const SampleOptions& options, std::array<int, kNumActions>* next_view = nullptr);

/// All samples of one scene for the given target states.
std::vector<TrainingSample> MakeTrainingSamples(const dataset::Dataset& data, int scene,
                                                const std::vector<int>& targets,
                                                const SampleOptions& options, Rng& rng);

/// Label-goal samples of one scene (NeoNav-Semantic): for each of `categories` with target views
/// in the scene (dataset::CategoryViews), every state that reaches one: the moves one action
/// closer to the nearest, or `stop` where the semantic suite succeeds (within `semantic_steps`
/// actions of a view with the goal-region label; at a view with the target label).
std::vector<TrainingSample> MakeLabelSamples(const dataset::Dataset& data, int scene,
                                             const std::vector<std::string>& categories,
                                             const SampleOptions& options, int semantic_steps, Rng& rng);

}  // namespace mjnav::agent
