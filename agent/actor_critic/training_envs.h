#pragma once
// Training environments of the actor-critic agents (paper supplement): many episodes at once on
// the datasets' graphs, no rendering. An episode goes from a random start to one of a training
// scene's target views (or, for label goals, to a category: within `semantic_steps` actions of
// any of its views, as the semantic suite scores) and ends at `stop` or after `max_steps` actions. The reward is the
// supplement's r_t = Geo(x_{t-1}, g) - Geo(x_t, g) + zeta, plus `success_reward` when stop is
// issued inside the goal region and `collision_reward` when a move collides (the agent stays).
// Geodesics and the goal region are the benchmark's (benchmark/scene_graph.h); finished
// episodes are benchmark::EpisodeResult, scored with benchmark::Score. No torch here.

#include <array>
#include <cstdint>
#include <vector>

#include "agent/common/training_samples.h"
#include "benchmark/episodes.h"
#include "core/rng.h"
#include "dataset/dataset.h"

namespace mjnav::agent {

struct RewardSettings {
  double zeta = -0.01;             ///< time penalty per action
  double success_reward = 10.0;    ///< stop inside the goal region
  double collision_reward = -0.2;  ///< a move that collides
  int max_steps = 100;
  benchmark::GoalRegion region;    ///< the benchmark's goal region (its heading test strict)
  bool stop_in_goal_region = true; ///< the expert's stop label (SampleOptions)
  int semantic_steps = 5;          ///< label goals: the goal region, actions from a view of the category
};

/// What one environment shows the agent before its next action.
struct EnvObservation {
  int scene = 0;
  int state = 0;
  int target = 0;        ///< the target view; for a label goal the category's view nearest the start
  int goal_label = -1;   ///< label goal: index into benchmark::SemanticCategories(); -1 for a view goal
  int prev_action = -1;  ///< -1 at the start of an episode
  int step = 0;          ///< actions taken in this episode
  uint8_t optimal = 0;   ///< the expert's multi-hot optimal actions (OptimalActions)
};

struct StepOutcome {
  double reward = 0;
  bool done = false;     ///< the episode ended with this action (a new one has begun)
  bool success = false;
  bool collided = false;
};

class TrainingEnvs {
 public:
  /// `targets[k]` are the target states of `scenes[k]`; every scene needs one reachable target.
  TrainingEnvs(std::vector<const dataset::Dataset*> scenes, const std::vector<std::vector<int>>& targets,
               const RewardSettings& settings, int count);
  /// Label goals: every benchmark::SemanticCategories() category with target views in a scene
  /// (dataset::CategoryViews) is a goal of that scene; fails when no scene has one.
  TrainingEnvs(std::vector<const dataset::Dataset*> scenes, const RewardSettings& settings, int count);

  int size() const { return int(envs_.size()); }
  const EnvObservation& observation(int env) const { return envs_[size_t(env)].obs; }
  const RewardSettings& settings() const { return settings_; }

  /// Starts a new episode in every environment, drawn with `rng` (training restarts them at
  /// each checkpoint, so a resumed run equals a straight one). Episodes cut short are dropped.
  void Restart(Rng& rng);
  /// Applies `action` in `env`; at the end of an episode records it and starts the next.
  StepOutcome Step(int env, int action, Rng& rng);
  /// One of the expert's optimal actions at `env`, uniformly (behaviour cloning).
  int ExpertAction(int env, Rng& rng) const;
  /// TD-Semantic's regression targets at `env` (Mousavian et al.): 0.5 (d(s) - d(next)) for a
  /// move, d the fewest actions to the goal region; -1 for a move that collides or leaves every
  /// path to the goal, and for stop outside the goal region; stop inside it 0.5.
  std::array<float, kNumActions> ActionValues(int env) const;

  /// A transition from a random goal's reachable state by a random action, with its reward
  /// (what I2A's environment model learns).
  struct Transition {
    int scene = 0, state = 0, target = 0, action = 0, next = 0;
    double reward = 0;
  };
  Transition SampleTransition(Rng& rng) const;

  /// Episodes finished since the last call, handed over.
  std::vector<benchmark::EpisodeResult> TakeFinished();

 private:
  struct Goal {
    int scene = 0, target = 0, label = -1;
    std::vector<int> steps;          ///< fewest actions to the target view (any view of the label) per state
    std::vector<int> nearest;        ///< label goals: the nearest view of the category per state
    std::vector<int> to_region;      ///< fewest actions into the goal region per state
    std::vector<uint8_t> optimal;    ///< the expert's optimal actions per state (OptimalActions)
    std::vector<double> geodesic;    ///< metres to the target node per node
    std::vector<char> inside;        ///< goal region per state
    std::vector<int> starts;         ///< states that reach the target, outside its goal region
    std::vector<int> reach;          ///< states that reach the target
  };
  struct Env {
    EnvObservation obs;
    const Goal* goal = nullptr;
    benchmark::EpisodeResult episode;
  };
  /// The starts, reach, optimal actions and distances into the region of a goal whose steps,
  /// geodesic and inside are set; false when no other state reaches it.
  bool Complete(const dataset::Dataset& d, Goal& goal) const;
  void Begin(Env& env, Rng& rng);
  /// The outcome of `action` at `state` towards `goal`; `next` receives the state after it.
  StepOutcome Apply(const Goal& goal, int state, int action, int* next) const;

  std::vector<const dataset::Dataset*> scenes_;
  RewardSettings settings_;
  SampleOptions labels_;
  std::vector<Goal> goals_;
  std::vector<Env> envs_;
  std::vector<benchmark::EpisodeResult> finished_;
};

/// n-step discounted returns of an unrolled segment: rewards[t][e], done[t][e] (the episode of
/// e ended at step t), bootstrap[e] = V of the state after the last step; R_t = r_t + tau *
/// R_{t+1}, cut where an episode ended. Returns [t][e].
std::vector<std::vector<double>> DiscountedReturns(const std::vector<std::vector<double>>& rewards,
                                                   const std::vector<std::vector<char>>& done,
                                                   const std::vector<double>& bootstrap, double tau);

}  // namespace mjnav::agent
