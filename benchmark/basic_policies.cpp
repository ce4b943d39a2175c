#include "benchmark/basic_policies.h"

#include <map>

#include "benchmark/scene_graph.h"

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
      const Plan& plan = PlanFor(q.scene, q.target);
      ActionProbabilities p{};
      if (q.state == q.target) {
        p[kStop] = 1;
      } else {
        int best = -1;
        double best_m = 0;
        for (int a = 0; a < kNumMoves; ++a) {
          int t = d.next[q.state][a];
          if (t < 0 || plan.actions[t] != plan.actions[q.state] - 1) continue;
          double m = plan.metres[d.node[t]];
          if (best < 0 || m < best_m - 1e-9) best = a, best_m = m;
        }
        p[best >= 0 ? best : kStop] = 1;
      }
      out.push_back(p);
    }
    return out;
  }

 private:
  struct Plan {
    std::vector<int> actions;
    std::vector<double> metres;
  };
  const Plan& PlanFor(int scene, int target) {
    auto key = std::make_pair(scene, target);
    auto it = plans_.find(key);
    if (it != plans_.end()) return it->second;
    const dataset::Dataset& d = *scenes_[scene];
    return plans_[key] = Plan{ActionsTo(d, target), GeodesicTo(d, d.node[target])};
  }
  std::vector<const dataset::Dataset*> scenes_;
  std::map<std::pair<int, int>, Plan> plans_;
};

}  // namespace

std::unique_ptr<Policy> MakeRandomPolicy() { return std::make_unique<RandomPolicy>(); }

std::unique_ptr<Policy> MakeOraclePolicy(const std::vector<const dataset::Dataset*>& scenes) {
  return std::make_unique<OraclePolicy>(scenes);
}

}  // namespace mjnav::benchmark
