// The stop probe: recall, precision and the ROC AUC of the stop score, on hand-made policies.

#include <catch2/catch.hpp>

#include <functional>
#include <set>

#include "benchmark/scene_graph.h"
#include "benchmark/stop_probe.h"
#include "support/lattice_dataset.h"

namespace mjnav::benchmark {
namespace {

/// Stops first where `stop_here(state, target)` says (stop probability 0.9, else 0.2).
class ScriptedPolicy : public Policy {
 public:
  explicit ScriptedPolicy(std::function<bool(int, int)> stop_here) : stop_here_(std::move(stop_here)) {}
  std::string name() const override { return "scripted"; }
  std::vector<ActionProbabilities> Act(const std::vector<PolicyQuery>& queries) override {
    std::vector<ActionProbabilities> out;
    for (const auto& q : queries) {
      ActionProbabilities p{};
      if (stop_here_(q.state, q.target))
        p[kStop] = 0.9f, p[kMoveForward] = 0.1f;
      else
        p[kMoveForward] = 0.8f, p[kStop] = 0.2f;
      out.push_back(p);
    }
    return out;
  }

 private:
  std::function<bool(int, int)> stop_here_;
};

TEST_CASE("RocAuc counts ties as a half and is 0.5 without one of the classes") {
  CHECK(RocAuc({0.1f, 0.2f, 0.8f, 0.9f}, {0, 0, 1, 1}) == Approx(1.0));
  CHECK(RocAuc({0.9f, 0.8f, 0.2f, 0.1f}, {0, 0, 1, 1}) == Approx(0.0));
  CHECK(RocAuc({0.5f, 0.5f, 0.5f, 0.5f}, {0, 1, 0, 1}) == Approx(0.5));
  // One positive above two negatives and below one: 2 of 3 pairs ranked right.
  CHECK(RocAuc({0.1f, 0.2f, 0.5f, 0.9f}, {0, 0, 1, 0}) == Approx(2.0 / 3.0));
  // A positive tied with a negative: that pair counts a half; (1 + 0.5) / 2.
  CHECK(RocAuc({0.1f, 0.5f, 0.5f}, {0, 0, 1}) == Approx(0.75));
  CHECK(RocAuc({0.3f, 0.4f}, {1, 1}) == Approx(0.5));
  CHECK_THROWS_WITH(RocAuc({0.3f}, {1, 0}), Catch::Contains("1 scores, 2 labels"));
}

TEST_CASE("the stop probe counts first choices in and out of the goal region") {
  const dataset::Dataset d = testing::LatticeDataset(6, 5);
  const int g = 4 * 14;  // an inner node, heading 0: 13 in-region states (13 nodes within 1 m, 1 heading)
  std::vector<const dataset::Dataset*> data = {&d};
  StopProbeOptions o;
  o.batch = 7;  // several batches, the last one short

  ScriptedPolicy exact([&](int s, int t) { return InGoalRegion(d, s, t, 1.0, 90.0); });
  StopProbeResult r = ProbeStop(exact, data, {{0, g}}, o);
  CHECK(r.states == d.num_states());
  CHECK(r.in_region == 13);
  CHECK(r.stops == 13);
  CHECK(r.recall() == Approx(1.0));
  CHECK(r.precision() == Approx(1.0));
  CHECK(r.auc == Approx(1.0));

  // Stopping at the target's node whatever the heading: the 3 other headings are false stops,
  // and 12 in-region states are missed.
  ScriptedPolicy node([&](int s, int t) { return d.node[s] == d.node[t]; });
  r = ProbeStop(node, data, {{0, g}}, o);
  CHECK(r.stops == 4);
  CHECK(r.stops_inside == 1);
  CHECK(r.recall() == Approx(1.0 / 13));
  CHECK(r.precision() == Approx(0.25));

  ScriptedPolicy never([](int, int) { return false; });
  r = ProbeStop(never, data, {{0, g}, {0, 0}}, o);
  CHECK(r.stops == 0);
  CHECK(r.precision() == 0.0);
  CHECK(r.auc == Approx(0.5));  // every score alike

  // Only states within 2 actions: every in-region state is (each is at most two translations away).
  o.max_actions = 2;
  r = ProbeStop(exact, data, {{0, g}}, o);
  CHECK(r.states < d.num_states());
  CHECK(r.in_region == 13);
  CHECK(r.recall() == Approx(1.0));

  CHECK_THROWS_WITH(ProbeStop(exact, data, {{1, 0}}, o), Catch::Contains("scene 1 out of range"));
  CHECK_THROWS_WITH(ProbeStop(exact, data, {{0, 100000}}, o), Catch::Contains("target state 100000 out of range"));
}

TEST_CASE("probe goals: the split's trained targets, or seeded other target views of each scene") {
  SplitScenes scenes;
  scenes.names = {"a", "b"};
  for (const auto& name : scenes.names) {
    dataset::Dataset d = testing::LatticeDataset(4, 4, {}, name);
    for (int k = 0; k < 3; ++k) {
      dataset::ObjectRecord o;
      o.id = k;
      o.category = k == 0 ? "Table" : k == 1 ? "Couch" : "TV";
      d.objects.push_back(o);
      for (int s = 4 * k; s < 4 * k + 4; ++s) d.visibility.push_back({s, k, 0.1f, {0, 0, 1, 1}, 1.0f, true});
    }
    scenes.data.push_back(d);
  }
  Split split;
  split.train = scenes.names;
  split.targets["a"] = {{1, 0, "Table", ""}, {5, 1, "Couch", ""}};
  split.targets["b"] = {{9, 2, "TV", ""}};

  const auto trained = ProbeGoals(split, "split.json", scenes, "trained", 3, 0);
  REQUIRE(trained.size() == 3);
  CHECK((trained[0].scene == 0 && trained[0].target == 1));
  CHECK((trained[1].scene == 0 && trained[1].target == 5));
  CHECK((trained[2].scene == 1 && trained[2].target == 9));

  const auto novel = ProbeGoals(split, "split.json", scenes, "novel", 2, 7);
  REQUIRE(novel.size() == 4);  // two a scene, none of them a trained target
  for (const auto& g : novel) {
    CHECK(g.target < 12);  // a view of an object
    const auto& mine = split.targets[scenes.names[size_t(g.scene)]];
    for (const auto& t : mine) CHECK(g.target != t.state);
  }
  const auto again = ProbeGoals(split, "split.json", scenes, "novel", 2, 7);
  for (size_t i = 0; i < novel.size(); ++i) CHECK(again[i].target == novel[i].target);

  Split none = split;
  none.targets.clear();
  CHECK_THROWS_WITH(ProbeGoals(none, "my split.json", scenes, "trained", 2, 0),
                    Catch::Contains("my split.json: no trained targets to probe"));
}

}  // namespace
}  // namespace mjnav::benchmark
