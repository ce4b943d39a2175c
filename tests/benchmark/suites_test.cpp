// The suites other than cross-scene: cross-target bins by actions from the nearest trained
// target, trained (the trained targets themselves), semantic goals (success within 5 actions of
// any view of the category), and the oracle's perfect score on every suite with and without stop.

#include <catch2/catch.hpp>

#include <set>

#include "benchmark/basic_policies.h"
#include "benchmark/metrics.h"
#include "benchmark/scene_graph.h"
#include "benchmark/task_sampler.h"
#include "support/lattice_dataset.h"

namespace mjnav::benchmark {
namespace {

/// A U-shaped corridor (long detours, up to ~20 actions) with one object per semantic and
/// cross-scene category, each seen well from a few states, and a Chair seen from every state.
dataset::Dataset House() {
  dataset::Dataset d = testing::UShapeDataset("house");
  std::vector<std::string> categories = {"Table", "Exit", "Couch", "Refrigerator", "Sink", "Microwave", "TV", "Chair"};
  for (const auto& c : categories) {
    dataset::ObjectRecord o;
    o.id = int(d.objects.size());
    o.category = c;
    d.objects.push_back(o);
  }
  // Category k is seen from the top corners and the bottom-left corner, heading k mod 4
  // (straight corridors from there give easy starts, the U long detours).
  auto state_at = [&](int i, int j, int heading) {
    for (int n = 0; n < d.num_nodes(); ++n)
      if (d.node_lattice[n] == std::array<int, 2>{i, j}) return n * 4 + heading;
    return -1;
  };
  for (int k = 0; k < 7; ++k)
    for (auto [i, j] : {std::pair{0, 6}, std::pair{8, 6}, std::pair{0, 0}})
      d.visibility.push_back({state_at(i, j, k % 4), k, 0.1f, {0, 0, 1, 1}, 1.0f, true});
  for (int s = 0; s < d.num_states(); ++s) d.visibility.push_back({s, 7, 0.05f, {0, 0, 1, 1}, 2.0f, true});
  return d;
}

TEST_CASE("cross-target: novel targets binned by actions from the nearest trained target") {
  dataset::Dataset d = House();
  const std::vector<int> trained = {0, 1};
  SamplerParams params;
  params.tasks_per_group = 60;
  params.novel_targets = 10;
  auto tasks = CrossTargetSuite({&d}, {trained}, params);
  REQUIRE(tasks.size() == 5 * 60);
  std::map<std::string, std::set<int>> targets_of;
  for (const auto& t : tasks) {
    // Computed independently: one reverse search per novel target, the nearest trained one.
    const std::vector<int> to_target = ActionsTo(d, t.target);
    const int n = std::min(to_target[trained[0]] < 0 ? 1000 : to_target[trained[0]],
                           to_target[trained[1]] < 0 ? 1000 : to_target[trained[1]]);
    CHECK(std::find(trained.begin(), trained.end(), t.target) == trained.end());  // novel
    bool in_bin = false;
    for (const auto& bin : CrossTargetBins()) in_bin |= t.group == BinName(bin) && n >= bin.first && n <= bin.second;
    CHECK(in_bin);
    CHECK(ActionsTo(d, t.target)[t.start] > 0);
    targets_of[t.group].insert(t.target);
  }
  REQUIRE(targets_of.size() == 5);
  for (const auto& [bin, targets] : targets_of) CHECK(targets.size() <= 2);  // 10 novel targets over 5 bins
  // Seeded.
  auto again = CrossTargetSuite({&d}, {trained}, params);
  for (size_t i = 0; i < tasks.size(); ++i) CHECK((again[i].start == tasks[i].start && again[i].target == tasks[i].target));
}

TEST_CASE("cross-target: a bin without novel targets is named with the distances found") {
  dataset::Dataset d = House();
  d.visibility.resize(21);  // only the few category views: nothing 14 to 16 actions away
  SamplerParams params;
  params.tasks_per_group = 10;
  CHECK_THROWS_WITH(CrossTargetSuite({&d}, {{d.num_states() / 2}}, params),
                    Catch::Contains("cross-target: bin [") && Catch::Contains("actions from a trained target"));
}

TEST_CASE("trained: the trained targets themselves, grouped by category, seeded, starts outside") {
  dataset::Dataset d = House();
  const std::vector<int> trained = {0, 1, 37};
  const std::vector<std::string> categories = {"Table", "", "Table"};
  SamplerParams params;
  params.tasks_per_group = 30;
  const std::vector<Task> tasks = TrainedTargetSuite({&d}, {trained}, {categories}, params);
  REQUIRE(tasks.size() == 2 * 30);
  std::map<std::string, std::set<int>> targets_of;
  for (const auto& t : tasks) {
    targets_of[t.group].insert(t.target);
    CHECK(!params.region.Contains(d, t.start, t.target));
    CHECK(ActionsTo(d, t.target)[t.start] > 0);
  }
  CHECK(targets_of == std::map<std::string, std::set<int>>{{"Table", {0, 37}}, {"other", {1}}});
  const std::vector<Task> again = TrainedTargetSuite({&d}, {trained}, {categories}, params);
  for (size_t i = 0; i < tasks.size(); ++i) CHECK((again[i].start == tasks[i].start && again[i].target == tasks[i].target));
  CHECK_THROWS_WITH(TrainedTargetSuite({&d}, {{}}, {{}}, params), Catch::Contains("the split has no trained targets"));
}

TEST_CASE("semantic: starts lie outside the goal region, success within 5 actions of any view") {
  dataset::Dataset d = House();
  SamplerParams params;
  params.tasks_per_group = 50;
  auto tasks = SemanticSuite({&d}, params);
  REQUIRE(tasks.size() == 5 * 50);
  for (const auto& t : tasks) {
    REQUIRE(t.goal_label >= 0);
    CHECK(t.group == SemanticCategories()[size_t(t.goal_label)]);
    std::vector<int> nearest;
    std::vector<int> steps = ActionsToAny(d, dataset::CategoryViews(d, t.group), &nearest);
    CHECK(steps[t.start] > 5);
    CHECK(t.target == nearest[t.start]);
  }
  // A policy that stops at once succeeds exactly at the states within 5 actions of a TV view.
  class StopNow : public Policy {
   public:
    std::string name() const override { return "stop"; }
    bool semantic_goals() const override { return true; }
    std::vector<ActionProbabilities> Act(const std::vector<PolicyQuery>& q) override {
      ActionProbabilities p{};
      p[kStop] = 1;
      return std::vector<ActionProbabilities>(q.size(), p);
    }
  } stop_now;
  const int tv = 4;
  std::vector<int> steps = ActionsToAny(d, dataset::CategoryViews(d, "TV"));
  std::vector<Task> at;
  for (int s = 0; s < d.num_states(); ++s)
    if (steps[s] >= 0) at.push_back({0, s, dataset::CategoryViews(d, "TV")[0], "TV", tv});
  auto episodes = RunEpisodes({&d}, at, stop_now, EpisodeSettings{});
  for (const auto& e : episodes) CHECK(e.success == (steps[e.task.start] <= 5));
}

TEST_CASE("the oracle scores SR 100% and SPL in actions 1.0 on every suite, with and without stop") {
  dataset::Dataset d = House();
  SamplerParams params;
  params.tasks_per_group = 40;
  params.novel_targets = 10;
  std::vector<const dataset::Dataset*> scenes = {&d};
  std::map<std::string, std::vector<Task>> suites = {{"cross-scene", CrossSceneSuite(scenes, params)},
                                                     {"reversed", ReversedSuite(scenes, params)},
                                                     {"cross-target", CrossTargetSuite(scenes, {{0, 1}}, params)},
                                                     {"trained", TrainedTargetSuite(scenes, {{0, 1}}, {{"a", "b"}}, params)},
                                                     {"semantic", SemanticSuite(scenes, params)}};
  for (const auto& [name, tasks] : suites)
    for (bool stop : {true, false}) {
      INFO(name << " stop " << stop);
      auto oracle = MakeOraclePolicy(scenes);
      EpisodeSettings settings;
      settings.stop = stop;
      Scores s = Score(RunEpisodes(scenes, tasks, *oracle, settings));
      CHECK(s.episodes == int(tasks.size()));
      CHECK(s.success_rate == Approx(1.0));
      CHECK(s.spl_actions == Approx(1.0));
      // On a K = 4 lattice the fewest actions are the fewest metres to a view (moves go four
      // ways without turning); to a semantic region the fewest actions can end at a farther
      // location facing the right way.
      if (name != "semantic") CHECK(s.spl_metric == Approx(1.0));
    }
}

}  // namespace
}  // namespace mjnav::benchmark
