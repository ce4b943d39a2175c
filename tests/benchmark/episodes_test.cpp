// Episodes and metrics on small graphs: SPL by hand, the oracle's perfect score, the random
// agent against an independent Monte-Carlo estimate, collision fallback, stop semantics.

#include <cmath>

#include <catch2/catch.hpp>

#include <algorithm>

#include "benchmark/basic_policies.h"
#include "benchmark/episode_records.h"
#include "benchmark/episodes.h"
#include "benchmark/metrics.h"
#include "benchmark/scene_graph.h"
#include "benchmark/task_sampler.h"
#include "core/rng.h"
#include "support/episode_checks.h"
#include "support/lattice_dataset.h"

namespace mjnav::benchmark {
namespace {

/// A 5 x 4 lattice at 0.5 m with one blocked point, K = 4.
dataset::Dataset Lattice() { return testing::LatticeDataset(5, 4, {{2, 1}}); }

class FixedPolicy : public Policy {
 public:
  explicit FixedPolicy(ActionProbabilities p) : p_(p) {}
  std::string name() const override { return "fixed"; }
  std::vector<ActionProbabilities> Act(const std::vector<PolicyQuery>& q) override {
    return std::vector<ActionProbabilities>(q.size(), p_);
  }

 private:
  ActionProbabilities p_;
};

TEST_CASE("BFS counts actions and geodesics count metres") {
  dataset::Dataset d = testing::LatticeDataset(5, 3, {{2, 0}, {2, 1}});  // a wall with a gap at the top row
  auto state_at = [&](int i, int j, int heading) {
    for (int n = 0; n < d.num_nodes(); ++n)
      if (d.node_lattice[n] == std::array<int, 2>{i, j}) return n * 4 + heading;
    return -1;
  };
  const int target = state_at(4, 0, 0), from = state_at(0, 0, 0);
  auto steps = ActionsTo(d, target);
  // From (0,0) facing east: left 2 (or rotate+forward), forward 4, right 2.
  CHECK(steps[from] == 8);
  CHECK(steps[target] == 0);
  CHECK(ActionsFromAny(d, {from})[target] == 8);
  auto geo = GeodesicTo(d, d.node[target]);
  CHECK(geo[d.node[from]] == Approx(8 * 0.5));
  CHECK(geo[d.node[target]] == 0.0);
}

TEST_CASE("SPL and success rate on hand-computed episodes") {
  EpisodeResult a, b, c;
  a.success = true, a.geodesic_m = 2.0, a.path_m = 4.0, a.shortest_actions = 4, a.actions.assign(8, kMoveForward);
  b.success = true, b.geodesic_m = 3.0, b.path_m = 3.0, b.shortest_actions = 6, b.actions.assign(6, kMoveLeft);
  b.actions.push_back(kStop);  // the stop is not counted in the path
  c.success = false, c.geodesic_m = 1.0, c.path_m = 0.5, c.shortest_actions = 2, c.actions.resize(100);
  c.collisions = 3;
  Scores s = Score({a, b, c});
  CHECK(s.success_rate == Approx(2.0 / 3));
  CHECK(s.spl_metric == Approx((0.5 + 1.0 + 0.0) / 3));
  CHECK(s.spl_actions == Approx((0.5 + 1.0) / 3));
  CHECK(s.collisions == Approx(1.0));
  CHECK(s.length == Approx((8 + 7 + 100) / 3.0));
}

std::vector<Task> AllPairs(const dataset::Dataset& d, int every) {
  std::vector<Task> tasks;
  for (int s = 0; s < d.num_states(); s += every)
    for (int t = 1; t < d.num_states(); t += every + 2)
      if (s != t) tasks.push_back({0, s, t, "all"});
  return tasks;
}

TEST_CASE("the oracle scores SR 100% and metric SPL 1.0 with and without stop") {
  dataset::Dataset d = Lattice();
  std::vector<const dataset::Dataset*> scenes = {&d};
  auto oracle = MakeOraclePolicy(scenes);
  std::vector<Task> tasks = AllPairs(d, 3);
  REQUIRE(tasks.size() > 100);
  for (bool stop : {true, false}) {
    EpisodeSettings settings;
    settings.stop = stop;
    Scores s = Score(RunEpisodes(scenes, tasks, *oracle, settings));
    CHECK(s.success_rate == 1.0);
    CHECK(s.spl_metric == Approx(1.0));
    CHECK(s.collisions == 0.0);
    if (stop) CHECK(s.spl_actions == Approx(1.0));
    // Every episode reaches the region; with stop each ends by a stop inside it.
    CHECK(s.reached == s.episodes);
    CHECK(s.stops == (stop ? s.episodes : 0));
    if (stop) CHECK(s.stop_precision == 1.0);
    if (stop) CHECK(s.stop_recall == 1.0);
  }
}

/// A lattice of `views` headings per node (no views rendered).
dataset::Dataset LatticeWithHeadings(int ni, int nj, int views) {
  GridParams grid;
  grid.views = views;
  std::vector<uint8_t> free(size_t(ni * nj), 1);
  NavGraph g = BuildLatticeGraph(grid, {0, 0}, ni, nj, free, [](const Eigen::Vector2d&, const Eigen::Vector2d&) { return true; });
  dataset::Dataset d;
  d.scene = "k" + std::to_string(views);
  dataset::FillStatesFromGraph(g, d);
  return d;
}

TEST_CASE("the goal region's heading test: strict as the authors' code, inclusive by name") {
  // The headings of the target's node inside the region with a tolerance of 90 degrees.
  auto inside = [](int views, HeadingTest test) {
    dataset::Dataset d = LatticeWithHeadings(3, 3, views);
    const int target = 0;  // node 0, heading 0
    std::vector<double> headings;
    for (int s = 0; s < d.num_states(); ++s)
      if (d.node[s] == d.node[target] && InGoalRegion(d, s, target, 1.0, 90.0, test)) {
        double h = d.heading_deg[s] > 180 ? d.heading_deg[s] - 360 : d.heading_deg[s];
        headings.push_back(std::round(h));
      }
    std::sort(headings.begin(), headings.end());
    return headings;
  };
  CHECK(inside(4, HeadingTest::kStrict) == std::vector<double>{0});
  CHECK(inside(6, HeadingTest::kStrict) == std::vector<double>{-60, 0, 60});
  CHECK(inside(12, HeadingTest::kStrict) == std::vector<double>{-60, -30, 0, 30, 60});
  CHECK(inside(4, HeadingTest::kInclusive) == std::vector<double>{-90, 0, 90});
  CHECK(inside(12, HeadingTest::kInclusive) == std::vector<double>{-90, -60, -30, 0, 30, 60, 90});
  // A tolerance of 0 keeps the target's own heading under either test.
  dataset::Dataset d = LatticeWithHeadings(2, 2, 4);
  CHECK(InGoalRegion(d, 0, 0, 1.0, 0.0, HeadingTest::kStrict));
  CHECK_FALSE(InGoalRegion(d, 1, 0, 1.0, 0.0, HeadingTest::kInclusive));
  CHECK(ParseHeadingTest("strict", "--goal-heading") == HeadingTest::kStrict);
  CHECK_THROWS_WITH(ParseHeadingTest("loose", "--goal-heading"), Catch::Contains("--goal-heading: loose: expected strict"));
}

TEST_CASE("on a scan with noisy image positions the oracle takes the fewest actions: SPL in actions 1") {
  // AVD's images of one location lie up to ~12 cm apart and its lattice is irregular: jitter a
  // K = 6 lattice's locations by up to 12 cm (seeded). Fewest actions and fewest metres then
  // part ways: the metrically shortest way takes extra turns to line up with a diagonal.
  dataset::Dataset d = LatticeWithHeadings(7, 6, 6);
  Rng rng(7);
  std::vector<Eigen::Vector2d> moved = d.node_position;
  for (auto& p : moved) p += Eigen::Vector2d(0.24 * (Uniform01(rng) - 0.5), 0.24 * (Uniform01(rng) - 0.5));
  for (int s = 0; s < d.num_states(); ++s) d.position[s].head<2>() += moved[d.node[s]] - d.node_position[d.node[s]];
  d.node_position = moved;
  std::vector<const dataset::Dataset*> scenes = {&d};
  std::vector<Task> tasks = AllPairs(d, 5);
  REQUIRE(tasks.size() > 100);
  EpisodeSettings settings;
  auto episodes = RunEpisodes(scenes, tasks, *MakeOraclePolicy(scenes), settings);
  Scores s = Score(episodes);
  CHECK(s.success_rate == 1.0);
  CHECK(s.spl_actions == Approx(1.0));
  for (const auto& e : episodes) CHECK(int(e.actions.size()) - 1 == e.shortest_actions);
  // The test means something: here the path of fewest actions is metrically longer than the
  // geodesic on some tasks (metric SPL below 1), so a metrically shortest oracle would have
  // taken more actions on them.
  CHECK(s.spl_metric < 0.999);
}

TEST_CASE("semantic SPL: L is the shortest way to the goal region, not to the view") {
  // A corridor 1 x 12 facing +x; a TV seen from the far end (node 11, heading 0). With a
  // semantic step radius of 2 the region is every state within 2 actions of that view: nodes
  // 9..11 facing +x and a few turned ones.
  dataset::Dataset d = testing::LatticeDataset(12, 1);
  for (const std::string& c : SemanticCategories()) {
    dataset::ObjectRecord o;
    o.id = int(d.objects.size());
    o.category = c;
    d.objects.push_back(o);
  }
  auto state_at = [&](int i, int heading) {
    for (int n = 0; n < d.num_nodes(); ++n)
      if (d.node_lattice[n] == std::array<int, 2>{i, 0}) return n * 4 + heading;
    return -1;
  };
  const int tv = int(std::find(SemanticCategories().begin(), SemanticCategories().end(), "TV") - SemanticCategories().begin());
  const int view = state_at(11, 0);
  d.visibility.push_back({view, tv, 0.1f, {0, 0, 1, 1}, 1.0f, true});
  EpisodeSettings settings;
  settings.semantic_steps = 2;
  // From node 0 facing +x: 9 moves forward reach node 9, the region's edge (2 from the view).
  const Task task{0, state_at(0, 0), view, "TV", tv};
  class Script : public Policy {
   public:
    explicit Script(int moves) : moves_(moves) {}
    std::string name() const override { return "script"; }
    bool semantic_goals() const override { return true; }
    std::vector<ActionProbabilities> Act(const std::vector<PolicyQuery>& q) override {
      ActionProbabilities p{};
      p[q[0].step < moves_ ? kMoveForward : kStop] = 1;
      return {p};
    }
    int moves_;
  };
  for (int moves : {9, 10, 11}) {
    INFO(moves << " moves, then stop");
    Script script(moves);
    auto e = RunEpisodes({&d}, {task}, script, settings)[0];
    REQUIRE(e.success);
    CHECK(e.shortest_actions == 9);
    CHECK(e.geodesic_m == Approx(4.5));
    Scores s = Score({e});
    CHECK(s.spl_actions == Approx(9.0 / moves));
    CHECK(s.spl_metric == Approx(9.0 / moves));
  }
  // The oracle walks to the region's nearest state, not to the view: SPL 1 in both.
  auto oracle = MakeOraclePolicy({&d}, settings.semantic_steps);
  auto o = RunEpisodes({&d}, {task}, *oracle, settings)[0];
  CHECK(o.success);
  CHECK(o.actions.size() == 10);  // 9 moves and the stop
  CHECK(Score({o}).spl_actions == Approx(1.0));
  CHECK(Score({o}).spl_metric == Approx(1.0));
}

TEST_CASE("stop precision and recall on hand-made episodes") {
  EpisodeResult inside, outside, missed, never;
  inside.success = inside.stopped = inside.reached = true;  // stopped in the region
  outside.stopped = true;                                   // stopped before reaching it
  missed.reached = true;                                    // passed through, never stopped
  Scores s = Score({inside, outside, missed, never});
  CHECK(s.stops == 2);
  CHECK(s.reached == 2);
  CHECK(s.stop_precision == Approx(0.5));
  CHECK(s.stop_recall == Approx(0.5));
  Scores none = Score({missed, never});
  CHECK(std::isnan(none.stop_precision));  // no stop issued: undefined
  CHECK(none.stop_recall == 0.0);
  CHECK(std::isnan(Score({never}).stop_recall));  // nobody reached the region
}

TEST_CASE("the random agent's success matches an independent Monte-Carlo estimate") {
  dataset::Dataset d = Lattice();
  std::vector<const dataset::Dataset*> scenes = {&d};
  const int start = 0, target = d.num_states() - 1, runs = 4000, budget = 30;
  EpisodeSettings settings;
  settings.stop = false;
  settings.max_steps = budget;
  settings.seed = 5;
  std::vector<Task> tasks(runs, Task{0, start, target, "x"});
  auto random = MakeRandomPolicy();
  double env = Score(RunEpisodes(scenes, tasks, *random, settings)).success_rate;
  // Independent simulation: uniform over the 6 moves, a colliding move replaced by a uniform
  // choice among the rest (what drawing without replacement amounts to).
  std::mt19937 gen(123);
  int hits = 0;
  for (int r = 0; r < runs; ++r) {
    int s = start;
    for (int k = 0; k < budget; ++k) {
      std::vector<int> moves = {0, 1, 2, 3, 4, 5};
      std::shuffle(moves.begin(), moves.end(), gen);
      for (int a : moves)
        if (d.next[s][a] >= 0) {
          s = d.next[s][a];
          break;
        }
      if (InGoalRegion(d, s, target, 1.0, 90.0)) {
        ++hits;
        break;
      }
    }
  }
  double mc = double(hits) / runs;
  CHECK(env == Approx(mc).margin(0.035));
  CHECK(env > 0.05);
  CHECK(env < 0.95);
}

TEST_CASE("a colliding move is replaced by the next most probable action") {
  dataset::Dataset d = Lattice();
  // State 0: node (0, 0) facing +x... find a state whose forward collides.
  int s = -1;
  for (int x = 0; x < d.num_states() && s < 0; ++x)
    if (d.next[x][kMoveForward] < 0 && d.next[x][kMoveLeft] >= 0) s = x;
  REQUIRE(s >= 0);
  ActionProbabilities p{};
  p[kMoveForward] = 0.5f;
  p[kMoveLeft] = 0.3f;
  p[kRotateCw] = 0.2f;
  FixedPolicy policy(p);
  EpisodeSettings settings;
  settings.max_steps = 1;
  auto r = RunEpisodes({&d}, {{0, s, s == 0 ? 1 : 0, "x"}}, policy, settings);
  CHECK(r[0].actions == std::vector<int>{kMoveLeft});
  CHECK(r[0].states[1] == d.next[s][kMoveLeft]);
  CHECK(r[0].collisions == 1);
}

TEST_CASE("stop semantics with and without stop") {
  dataset::Dataset d = Lattice();
  ActionProbabilities stop_first{};
  stop_first[kStop] = 0.9f;
  stop_first[kRotateCcw] = 0.1f;
  FixedPolicy policy(stop_first);
  const int far = d.num_states() - 1;
  EpisodeSettings with;
  auto r = RunEpisodes({&d}, {{0, 0, far, "x"}, {0, 1, 0, "x"}}, policy, with);
  CHECK_FALSE(r[0].success);  // stop outside the goal region ends the episode as a failure
  CHECK(r[0].actions == std::vector<int>{kStop});
  // State 1 is node 0 turned by 90 degrees: outside the authors' (strict) region, inside the
  // inclusive one.
  CHECK_FALSE(r[1].success);
  EpisodeSettings inclusive;
  inclusive.region.heading = HeadingTest::kInclusive;
  CHECK(RunEpisodes({&d}, {{0, 1, 0, "x"}}, policy, inclusive)[0].success);
  EpisodeSettings without;
  without.stop = false;
  without.max_steps = 3;
  auto q = RunEpisodes({&d}, {{0, 0, far, "x"}}, policy, without);
  CHECK_FALSE(q[0].success);
  CHECK(q[0].actions == std::vector<int>(3, kRotateCcw));  // stop is never taken without stop
  // Without stop, entering the goal region is success.
  auto oracle = MakeOraclePolicy({&d});
  without.max_steps = 100;
  auto o = RunEpisodes({&d}, {{0, 0, far, "x"}}, *oracle, without);
  CHECK(o[0].success);
  CHECK(o[0].success);
  CHECK(o[0].actions.size() <= size_t(o[0].shortest_actions));  // the region is entered, at the latest at the view
  without.region.heading = HeadingTest::kInclusive;  // a wider region: entered before the view
  CHECK(RunEpisodes({&d}, {{0, 0, far, "x"}}, *oracle, without)[0].actions.size() < size_t(o[0].shortest_actions));
  without.region.heading = HeadingTest::kStrict;
  // With the full budget (the threshold curve) every episode makes max_steps moves, stop never
  // taken, and the path up to the region is the same as when it ends there.
  without.full_budget = true;
  without.max_steps = 40;
  auto full = RunEpisodes({&d}, {{0, 0, far, "x"}, {0, 1, 0, "x"}}, *oracle, without);
  for (const auto& e : full) {
    CHECK(e.actions.size() == 40);
    CHECK(std::count(e.actions.begin(), e.actions.end(), kStop) == 0);
    CHECK(e.success);
  }
  CHECK(std::equal(o[0].states.begin(), o[0].states.end(), full[0].states.begin()));
}

TEST_CASE("the same seed gives the same episodes") {
  dataset::Dataset d = Lattice();
  auto random = MakeRandomPolicy();
  EpisodeSettings settings;
  settings.seed = 9;
  std::vector<Task> tasks = AllPairs(d, 7);
  auto a = RunEpisodes({&d}, tasks, *random, settings);
  auto b = RunEpisodes({&d}, tasks, *random, settings);
  for (size_t i = 0; i < a.size(); ++i) CHECK(a[i].actions == b[i].actions);
  settings.seed = 10;
  auto c = RunEpisodes({&d}, tasks, *random, settings);
  int differ = 0;
  for (size_t i = 0; i < a.size(); ++i) differ += a[i].actions != c[i].actions;
  CHECK(differ > 0);
}

TEST_CASE("a shard's episodes are the unsharded run's, and their records read back exactly") {
  dataset::Dataset d = Lattice();
  auto random = MakeRandomPolicy();
  EpisodeSettings settings;
  settings.seed = 3;
  settings.stop = false;
  std::vector<Task> tasks = AllPairs(d, 5);
  const auto whole = RunEpisodes({&d}, tasks, *random, settings);
  // Shard 1 of 3: tasks 1, 4, 7, ... with their numbers in the suite.
  std::vector<Task> mine;
  std::vector<size_t> numbers;
  for (size_t k = 1; k < tasks.size(); k += 3) {
    mine.push_back(tasks[k]);
    numbers.push_back(k);
  }
  const auto part = RunEpisodes({&d}, mine, *random, settings, nullptr, numbers);
  REQUIRE(part.size() == numbers.size());
  for (size_t i = 0; i < part.size(); ++i) {
    const EpisodeResult& w = whole[numbers[i]];
    CHECK(part[i].actions == w.actions);
    CHECK(part[i].path_m == w.path_m);
    // Every field survives the record, doubles bit for bit.
    const Json text = ParseJson(EpisodeRecord(part[i], numbers[i]).dump(), "record");
    size_t index = 0;
    const EpisodeResult back = ReadEpisodeRecord(JsonField(text, "record"), tasks, {&d}, &index);
    CHECK(index == numbers[i]);
    testing::CheckSameEpisode(back, w);
  }
  // A record naming a state the scene does not have, or a task past the suite, is refused.
  Json bad = EpisodeRecord(part[0], numbers[0]);
  bad["states"][0] = 99999;
  size_t index = 0;
  CHECK_THROWS_WITH(ReadEpisodeRecord(JsonField(bad, "shard.json", "agents[0]"), tasks, {&d}, &index),
                    Catch::Contains("shard.json: agents[0].states[0]"));
  bad = EpisodeRecord(part[0], tasks.size());
  CHECK_THROWS_WITH(ReadEpisodeRecord(JsonField(bad, "shard.json"), tasks, {&d}, &index), Catch::Contains("task"));
}

TEST_CASE("a replay of an episode's actions gives its record, a forged record differs") {
  dataset::Dataset d = Lattice();
  auto random = MakeRandomPolicy();
  for (bool stop : {true, false}) {
    EpisodeSettings settings;
    settings.seed = 5;
    settings.stop = stop;
    settings.max_steps = 30;
    const std::vector<Task> tasks = AllPairs(d, 4);
    const auto episodes = RunEpisodes({&d}, tasks, *random, settings);
    EpisodeSettings full = settings;
    full.stop = false;
    full.full_budget = true;
    const auto full_episodes = RunEpisodes({&d}, tasks, *random, full);
    TaskGoalsCache cache, full_cache;
    for (size_t i = 0; i < episodes.size(); ++i) {
      CHECK(ReplayDifference({&d}, episodes[i], settings, cache) == "");
      CHECK(ReplayDifference({&d}, full_episodes[i], full, full_cache) == "");
    }
    EpisodeResult forged = episodes[0];
    forged.success = !forged.success;
    CHECK_THAT(ReplayDifference({&d}, forged, settings, cache), Catch::StartsWith("success:"));
    forged = episodes[0];
    forged.path_m += 1;
    CHECK_THAT(ReplayDifference({&d}, forged, settings, cache), Catch::StartsWith("path_m:"));
    forged = episodes[0];
    forged.actions.assign(31, 4);  // rotations: never collide
    forged.states.assign(32, forged.task.start);
    CHECK_THAT(ReplayDifference({&d}, forged, settings, cache), Catch::Contains("more than max_steps 30"));
    forged = episodes[0];
    forged.collisions = 1000;
    CHECK_THAT(ReplayDifference({&d}, forged, settings, cache), Catch::StartsWith("collisions:"));
    forged = full_episodes[0];
    forged.actions.pop_back();
    forged.states.pop_back();
    CHECK_THAT(ReplayDifference({&d}, forged, full, full_cache), Catch::Contains("before a stop, the goal or max_steps"));
  }
}

TEST_CASE("bad tasks fail naming the state") {
  dataset::Dataset d = Lattice();
  auto oracle = MakeOraclePolicy({&d});
  CHECK_THROWS_WITH(RunEpisodes({&d}, {{0, 0, 99999, "x"}}, *oracle, {}),
                    Catch::Contains("target 99999 is not a state of lattice"));
}

}  // namespace
}  // namespace mjnav::benchmark
