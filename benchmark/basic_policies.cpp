#include "benchmark/basic_policies.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <tuple>

#include "benchmark/episodes.h"

namespace mjnav::benchmark {

namespace {

class RandomPolicy : public Policy {
 public:
  std::string name() const override { return "random"; }
  bool stochastic() const override { return true; }
  bool semantic_goals() const override { return true; }
  std::vector<ActionProbabilities> Act(const std::vector<PolicyQuery>& queries) override {
    ActionProbabilities uniform;
    uniform.fill(1.0f / kNumActions);
    return std::vector<ActionProbabilities>(queries.size(), uniform);
  }
};

/// Actions, then metres, to the goal: the oracle's cost. Metres are compared with a tolerance so
/// that equal paths summed in another order tie.
struct Cost {
  int actions = std::numeric_limits<int>::max();
  double metres = std::numeric_limits<double>::infinity();
  bool operator<(const Cost& o) const {
    if (actions != o.actions) return actions < o.actions;
    return metres < o.metres - 1e-9;
  }
};

class OraclePolicy : public Policy {
 public:
  OraclePolicy(std::vector<const dataset::Dataset*> scenes, int semantic_steps)
      : scenes_(std::move(scenes)), semantic_steps_(semantic_steps) {}
  std::string name() const override { return "oracle"; }
  /// A semantic task's goal is its region: the oracle walks to its nearest state.
  bool semantic_goals() const override { return true; }
  std::vector<ActionProbabilities> Act(const std::vector<PolicyQuery>& queries) override {
    std::vector<ActionProbabilities> out;
    for (const auto& q : queries) {
      const dataset::Dataset& d = *scenes_[q.scene];
      const std::vector<Cost>& plan = PlanFor(q);
      ActionProbabilities p{};
      int best = -1;
      Cost best_cost = plan[q.state];
      if (plan[q.state].actions > 0) {
        for (int a = 0; a < kNumMoves; ++a) {
          int t = d.next[q.state][a];
          if (t < 0 || plan[t].actions == std::numeric_limits<int>::max()) continue;
          Cost c{plan[t].actions + 1, plan[t].metres + Step(d, q.state, t)};
          if (best < 0 || c < best_cost) best = a, best_cost = c;
        }
      }
      p[best >= 0 ? best : kStop] = 1;
      out.push_back(p);
    }
    return out;
  }

 private:
  /// Metres between the locations of two states (0 for a turn).
  static double Step(const dataset::Dataset& d, int from, int to) {
    return (d.node_position[d.node[to]] - d.node_position[d.node[from]]).norm();
  }
  /// The way of fewest actions from every state to the goal (the target view, or a semantic
  /// goal's region), the metrically shortest among those: its length in actions is the L of
  /// SPL in actions, so the oracle scores that SPL 1 (the paper's ground truth is the shortest
  /// path over the grid). On scans, whose image positions are noisy, metric SPL can be below 1.
  const std::vector<Cost>& PlanFor(const PolicyQuery& q) {
    const auto key = std::make_tuple(q.scene, q.goal_label, q.goal_label >= 0 ? -1 : q.target);
    auto it = plans_.find(key);
    if (it != plans_.end()) return it->second;
    const dataset::Dataset& d = *scenes_[q.scene];
    const int n = d.num_states();
    std::vector<std::vector<int>> into(n);
    for (int p = 0; p < n; ++p)
      for (int a = 0; a < kNumMoves; ++a)
        if (d.next[p][a] >= 0) into[d.next[p][a]].push_back(p);
    std::vector<Cost> cost(n);
    using Item = std::pair<Cost, int>;
    auto later = [](const Item& a, const Item& b) { return b.first < a.first; };
    std::priority_queue<Item, std::vector<Item>, decltype(later)> queue(later);
    std::vector<int> goal = {q.target};
    if (q.goal_label >= 0) {
      goal.clear();
      const std::vector<char> inside = SemanticGoalRegion(d, q.goal_label, semantic_steps_);
      for (int s = 0; s < n; ++s)
        if (inside[size_t(s)]) goal.push_back(s);
    }
    for (int g : goal) {
      cost[g] = {0, 0.0};
      queue.push({cost[g], g});
    }
    std::vector<char> done(n, 0);
    while (!queue.empty()) {
      const int s = queue.top().second;
      queue.pop();
      if (done[s]) continue;
      done[s] = 1;
      for (int p : into[s]) {
        Cost c{cost[s].actions + 1, cost[s].metres + Step(d, p, s)};
        if (!done[p] && c < cost[p]) {
          cost[p] = c;
          queue.push({c, p});
        }
      }
    }
    return plans_[key] = std::move(cost);
  }
  std::vector<const dataset::Dataset*> scenes_;
  int semantic_steps_;
  std::map<std::tuple<int, int, int>, std::vector<Cost>> plans_;  // (scene, label, target or -1)
};

}  // namespace

std::unique_ptr<Policy> MakeRandomPolicy() { return std::make_unique<RandomPolicy>(); }

std::unique_ptr<Policy> MakeOraclePolicy(const std::vector<const dataset::Dataset*>& scenes, int semantic_steps) {
  return std::make_unique<OraclePolicy>(scenes, semantic_steps);
}

}  // namespace mjnav::benchmark
