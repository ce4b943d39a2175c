#pragma once
// The agent interface of the benchmark: batched action probabilities for many episodes at
// once. Learned agents (agent/) and the simple ones (random, oracle) implement it; no torch.

#include <array>
#include <string>
#include <vector>

#include "core/nav_graph.h"

namespace mjnav::benchmark {

struct PolicyQuery {
  int scene = 0;        ///< index into the scenes the policy was given
  int state = 0;        ///< current state; its node's K views from its heading are the input
  int target = 0;       ///< target view (a state of the same scene)
  int prev_action = -1; ///< -1 at the start of an episode
  int goal_label = -1;  ///< semantic goal (index into SemanticCategories()); -1: the target view
  /// Which episode of the batch this is (stable over its steps) and its step, 0 at the start:
  /// recurrent agents keep their memory per episode and reset it at step 0. A call holds every
  /// episode still running: one missing from a call has ended.
  int episode = 0;
  int step = 0;
};

using ActionProbabilities = std::array<float, kNumActions>;

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  /// Stochastic policies have their action drawn from the probabilities; the others take the
  /// most probable one (the next one when it collides).
  virtual bool stochastic() const { return false; }
  /// Whether the policy can act on semantic goals (a category label instead of a target view).
  virtual bool semantic_goals() const { return false; }
  /// Whether it can act on target views (label-goal agents cannot).
  virtual bool view_goals() const { return true; }
  /// One probability vector per query, in order.
  virtual std::vector<ActionProbabilities> Act(const std::vector<PolicyQuery>& queries) = 0;
  /// How sure the policy is, per query, that it stands in the goal region (higher: surer); the
  /// stop probe ranks states by it. By default the probability it gives `stop`; an agent whose
  /// stop is a thresholded score (the goal checker) gives the score.
  virtual std::vector<float> StopScores(const std::vector<PolicyQuery>& queries) {
    std::vector<float> scores;
    for (const ActionProbabilities& p : Act(queries)) scores.push_back(p[kStop]);
    return scores;
  }
};

}  // namespace mjnav::benchmark
