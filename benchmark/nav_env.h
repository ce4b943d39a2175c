#pragma once
// Many navigation episodes stepped one action at a time, for the Python environment
// (mjnav.VectorEnv, docs/PYTHON.md): the tasks of a suite or tasks.json on the bench's
// transition table, goal regions and distances (benchmark/task_goals.h), the paper's shaped
// reward, and Gymnasium's next-step autoreset. No images here (dataset/view_gather.h), no torch.
//
// A gym step takes one action (Step), so a move that collides is not replaced by the policy's
// next preference as in the bench: the agent stays where it is, the step counts, and the
// collision penalty applies, as in the actor-critic training environments. With stop off,
// `stop` changes nothing (the agent stays, the step counts). StepPreferences takes the seven
// probabilities instead and applies the bench's rule (the paper's collision detection module).

#include <cstdint>
#include <vector>

#include "benchmark/episodes.h"
#include "benchmark/task_goals.h"
#include "core/rng.h"
#include "dataset/dataset.h"

namespace mjnav::benchmark {

/// The shaped reward (paper supplement, after Gordon et al.): per action
/// r_t = progress * (Geo(x_{t-1}, g) - Geo(x_t, g)) + step, plus `collision` when a move
/// collides, plus `success` when the episode succeeds (stop on: stop inside the goal region;
/// stop off: entering it). Geo is the bench's geodesic to the goal (metres, TaskGoals).
struct RewardTerms {
  double progress = 1.0;
  double step = -0.01;       ///< zeta, the time penalty
  double collision = -0.2;
  double success = 10.0;
};

struct NavEnvSettings {
  EpisodeSettings episodes;  ///< max_steps, the goal region, stop, semantic_steps (full_budget must be off)
  RewardTerms reward;
  bool shuffle = true;       ///< tasks in a seeded random order per pass; false: the suite's order
};

/// One environment after Reset or Step.
struct NavEnvSlot {
  int task = -1;          ///< index into the tasks of its current episode
  int prev_action = -1;   ///< -1 at an episode's start
  EpisodeResult episode;  ///< the episode so far, as the bench records it (a collided move is an action here)
  double geodesic_m = 0;  ///< Geo(x_t, g) now
  // What the last Step did here.
  double reward = 0;
  bool terminated = false;  ///< the episode ended: stop (stop on), or entering the goal region (stop off)
  bool truncated = false;   ///< max_steps actions without ending
  bool collided = false;
  bool began = false;       ///< this step ignored the action and began the next episode (autoreset)
  Rng rng;                  ///< StepPreferences' draws: the stream RunEpisodes gives the task (pass 0)

  int state() const { return episode.states.back(); }
  int steps() const { return int(episode.actions.size()); }
  bool ended() const { return terminated || truncated; }
};

class NavEnv {
 public:
  /// `tasks` on `scenes` (as bench runs them), Reset with the settings' seed; fails naming the task when one is out of range or,
  /// with stop off, starts inside its goal region (the bench scores that a success without an
  /// action; a gym episode needs one).
  NavEnv(std::vector<const dataset::Dataset*> scenes, std::vector<Task> tasks, const NavEnvSettings& settings,
         int num_envs);
  NavEnv(const NavEnv&) = delete;  // the slots point into its own goals
  NavEnv& operator=(const NavEnv&) = delete;

  int size() const { return int(slots_.size()); }
  const std::vector<Task>& tasks() const { return tasks_; }
  const NavEnvSlot& slot(int env) const { return slots_[size_t(env)]; }

  /// A new task order from `seed` (a seeded permutation per pass when shuffling); every
  /// environment begins the next task of it, in environment order.
  void Reset(uint64_t seed);
  /// Every environment abandons its episode and begins the next task of the current order.
  void BeginAll();
  /// One action (0..6) per environment, `actions[env]`; an environment whose episode ended at the
  /// previous step ignores its action and begins the next task (reward 0), as Gymnasium's
  /// next-step autoreset. Fails naming the environment on an action out of range, before any
  /// environment moves.
  void Step(const int64_t* actions);

  /// The bench's rule (RunEpisodes): `probabilities[env * 7 + a]`, finite, non-negative, not all
  /// 0. Each environment takes the first action of PreferenceOrder (the most probable first, or
  /// with `stochastic` drawn without replacement from the episode's stream, the one bench uses
  /// for the task on the first pass) that does not collide. The moves before it that collide
  /// count as collisions, and the penalty applies once. With stop off, stop is never chosen
  /// unless every move collides; then the episode ends there as in bench. Fails naming the
  /// environment on a bad row, before any environment moves. Autoreset as Step.
  void StepPreferences(const float* probabilities, bool stochastic);

  /// The expert's optimal actions at `env` now, as bits: `stop` inside the goal region (stop
  /// on), else every move one action closer to the goal (the target view; a semantic goal's
  /// region), by the bench's fewest actions. 0 where the goal cannot be reached and where the
  /// episode has ended (the next action is ignored).
  uint8_t OptimalActions(int env) const;
  /// The actions that do something at `env` now, as bits: the moves that do not collide, and
  /// stop when stop is on.
  uint8_t ActionMask(int env) const;
  /// Whether `env` now stands in its goal region.
  bool Inside(int env) const;

 private:
  void Begin(NavEnvSlot& slot);
  /// Takes `action` in `slot`; `fallbacks`: preferred moves that collided before it (StepPreferences).
  void Take(NavEnvSlot& slot, int action, int fallbacks);
  const TargetDistances& DistancesOf(const NavEnvSlot& slot) const { return *distances_[size_t(slot.task)]; }

  std::vector<const dataset::Dataset*> scenes_;
  std::vector<Task> tasks_;
  NavEnvSettings settings_;
  TaskGoals goals_;
  std::vector<const std::vector<char>*> region_;      ///< per task
  std::vector<const TargetDistances*> distances_;     ///< per task
  std::vector<NavEnvSlot> slots_;
  std::vector<size_t> order_;  ///< this pass's task order
  size_t next_ = 0;            ///< position in order_
  uint64_t seed_ = 0, pass_ = 0;
};

}  // namespace mjnav::benchmark
