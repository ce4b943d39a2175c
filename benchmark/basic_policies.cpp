#include "benchmark/basic_policies.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>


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

/// Metres, then actions, to a target state: the oracle's cost, compared with a tolerance so that
/// equal paths summed in another order tie.
struct Cost {
  double metres = std::numeric_limits<double>::infinity();
  int actions = 0;
  bool operator<(const Cost& o) const {
    if (metres < o.metres - 1e-9) return true;
    if (metres > o.metres + 1e-9) return false;
    return actions < o.actions;
  }
};

class OraclePolicy : public Policy {
 public:
  explicit OraclePolicy(std::vector<const dataset::Dataset*> scenes) : scenes_(std::move(scenes)) {}
  std::string name() const override { return "oracle"; }
  /// A semantic task's target is the goal view nearest its start: the oracle walks there.
  bool semantic_goals() const override { return true; }
  std::vector<ActionProbabilities> Act(const std::vector<PolicyQuery>& queries) override {
    std::vector<ActionProbabilities> out;
    for (const auto& q : queries) {
      const dataset::Dataset& d = *scenes_[q.scene];
      const std::vector<Cost>& plan = PlanFor(q.scene, q.target);
      ActionProbabilities p{};
      int best = -1;
      Cost best_cost = plan[q.state];
      if (q.state != q.target) {
        for (int a = 0; a < kNumMoves; ++a) {
          int t = d.next[q.state][a];
          if (t < 0 || !std::isfinite(plan[t].metres)) continue;
          Cost c{plan[t].metres + Step(d, q.state, t), plan[t].actions + 1};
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
  /// The metrically shortest way from every state to `target` (fewest actions among those):
  /// its length is the geodesic L of SPL, so the oracle scores metric SPL 1 on scans too, where
  /// the path of fewest actions can be a few cm longer.
  const std::vector<Cost>& PlanFor(int scene, int target) {
    auto key = std::make_pair(scene, target);
    auto it = plans_.find(key);
    if (it != plans_.end()) return it->second;
    const dataset::Dataset& d = *scenes_[scene];
    const int n = d.num_states();
    std::vector<std::vector<int>> into(n);
    for (int p = 0; p < n; ++p)
      for (int a = 0; a < kNumMoves; ++a)
        if (d.next[p][a] >= 0) into[d.next[p][a]].push_back(p);
    std::vector<Cost> cost(n);
    using Item = std::pair<Cost, int>;
    auto later = [](const Item& a, const Item& b) { return b.first < a.first; };
    std::priority_queue<Item, std::vector<Item>, decltype(later)> queue(later);
    cost[target] = {0.0, 0};
    queue.push({cost[target], target});
    std::vector<char> done(n, 0);
    while (!queue.empty()) {
      const int s = queue.top().second;
      queue.pop();
      if (done[s]) continue;
      done[s] = 1;
      for (int p : into[s]) {
        Cost c{cost[s].metres + Step(d, p, s), cost[s].actions + 1};
        if (!done[p] && c < cost[p]) {
          cost[p] = c;
          queue.push({c, p});
        }
      }
    }
    return plans_[key] = std::move(cost);
  }
  std::vector<const dataset::Dataset*> scenes_;
  std::map<std::pair<int, int>, std::vector<Cost>> plans_;
};

}  // namespace

std::unique_ptr<Policy> MakeRandomPolicy() { return std::make_unique<RandomPolicy>(); }

std::unique_ptr<Policy> MakeOraclePolicy(const std::vector<const dataset::Dataset*>& scenes) {
  return std::make_unique<OraclePolicy>(scenes);
}

}  // namespace mjnav::benchmark
