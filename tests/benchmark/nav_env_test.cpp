// The stepped environment behind mjnav.VectorEnv (benchmark/nav_env.h): the shaped reward by
// hand on an open lattice (geodesic = 0.5 m per lattice step), collisions that stay, stop on
// and off, truncation, next-step autoreset, the seeded task order, the expert's optimal
// actions, the oracle's bench episodes replayed through it, and bench's own rule
// (StepPreferences) giving RunEpisodes' episodes.

#include <catch2/catch.hpp>

#include <set>

#include "benchmark/basic_policies.h"
#include "benchmark/nav_env.h"
#include "benchmark/scene_graph.h"
#include "benchmark/task_sampler.h"
#include "support/episode_checks.h"
#include "support/lattice_dataset.h"

namespace mjnav::benchmark {
namespace {

/// The state at lattice point (i, j) with `heading` (0 = +x, counter-clockwise, K = 4).
int StateAt(const dataset::Dataset& d, int i, int j, int heading) {
  for (int n = 0; n < d.num_nodes(); ++n)
    if (d.node_lattice[size_t(n)] == std::array<int, 2>{i, j}) return n * 4 + heading;
  FAIL("no lattice point " << i << ", " << j);
  return -1;
}

NavEnvSettings Settings(bool stop) {
  NavEnvSettings s;
  s.episodes.stop = stop;
  s.shuffle = false;
  return s;
}

/// `count` tasks on the U-shaped corridor towards two target views at its far ends, seeded.
std::vector<Task> TwoGoalTasks(const dataset::Dataset& u, int count, uint64_t seed) {
  Rng rng(seed);
  return SampleTasks({&u}, {{0, {StateAt(u, 8, 0, 1)}, -1}, {0, {StateAt(u, 0, 6, 3)}, -1}}, count, "g",
                     SamplerParams{}, rng);
}

/// Steps environment 0 of a one-environment NavEnv; returns its reward.
double Act(NavEnv& env, int action) {
  const int64_t a = action;
  env.Step(&a);
  return env.slot(0).reward;
}

TEST_CASE("NavEnv: the shaped reward summed over an episode is the paper's formula by hand") {
  const dataset::Dataset d = testing::LatticeDataset(6, 4);  // open: the geodesic is 0.5 m per lattice step
  const int start = StateAt(d, 0, 0, 0), target = StateAt(d, 5, 0, 0);
  NavEnvSettings s = Settings(true);
  s.reward = {1.5, -0.02, -0.3, 7.0};
  NavEnv env({&d}, {{0, start, target, "g", -1}}, s, 1);
  // Facing +x at (0, 0): back collides (x = -1); forward 4 to (4, 0), 0.5 m from the target and
  // in its goal region; a turn (no progress) and a turn back; stop inside.
  double sum = 0;
  sum += Act(env, kMoveBack);
  CHECK(env.slot(0).collided);
  CHECK(env.slot(0).state() == start);
  for (int k = 0; k < 4; ++k) sum += Act(env, kMoveForward);
  sum += Act(env, kRotateCcw);
  sum += Act(env, kRotateCw);
  CHECK(env.slot(0).state() == StateAt(d, 4, 0, 0));
  CHECK(env.Inside(0));
  sum += Act(env, kStop);
  const NavEnvSlot& slot = env.slot(0);
  CHECK(slot.terminated);
  CHECK(!slot.truncated);
  CHECK(slot.episode.success);
  CHECK(slot.episode.stopped);
  CHECK(slot.episode.collisions == 1);
  CHECK(slot.episode.path_m == Approx(2.0));
  CHECK(slot.episode.geodesic_m == Approx(2.5));
  // 8 actions: progress 2.5 - 0.5 m, one collision, a successful stop.
  CHECK(sum == Approx(1.5 * (2.5 - 0.5) + 8 * -0.02 + -0.3 + 7.0));
}

TEST_CASE("NavEnv: a stop outside fails, with stop off stop changes nothing and entering succeeds") {
  const dataset::Dataset d = testing::LatticeDataset(6, 4);
  const int start = StateAt(d, 0, 0, 0), target = StateAt(d, 5, 0, 0);
  {
    NavEnv env({&d}, {{0, start, target, "g", -1}}, Settings(true), 1);
    const double r = Act(env, kStop);
    CHECK(env.slot(0).terminated);
    CHECK(!env.slot(0).episode.success);
    CHECK(r == Approx(-0.01));
  }
  NavEnv env({&d}, {{0, start, target, "g", -1}}, Settings(false), 1);
  CHECK(Act(env, kStop) == Approx(-0.01));
  CHECK(!env.slot(0).ended());
  CHECK(env.slot(0).state() == start);
  CHECK((env.ActionMask(0) >> kStop & 1) == 0);
  for (int k = 0; k < 2; ++k) {
    Act(env, kMoveForward);
    CHECK(!env.slot(0).ended());
  }
  const double r = Act(env, kMoveForward);  // (3, 0): 1 m from the target, inside (within 1 m)
  CHECK(env.slot(0).terminated);
  CHECK(env.slot(0).episode.success);
  CHECK(r == Approx(0.5 - 0.01 + 10.0));
  // A task that starts inside its goal region has no step to take with stop off.
  CHECK_THROWS_WITH(NavEnv({&d}, {{0, StateAt(d, 4, 0, 0), target, "g", -1}}, Settings(false), 1),
                    Catch::Contains("task 0: starts inside its goal region"));
}

TEST_CASE("NavEnv: truncation at max_steps, then next-step autoreset to the next task") {
  const dataset::Dataset d = testing::LatticeDataset(6, 4);
  const std::vector<Task> tasks = {{0, StateAt(d, 0, 0, 0), StateAt(d, 5, 3, 0), "a", -1},
                                   {0, StateAt(d, 0, 3, 1), StateAt(d, 5, 0, 2), "b", -1}};
  NavEnvSettings s = Settings(true);
  s.episodes.max_steps = 3;
  NavEnv env({&d}, tasks, s, 1);
  CHECK(env.slot(0).task == 0);
  CHECK(env.slot(0).began);
  for (int k = 0; k < 3; ++k) {
    CHECK(!env.slot(0).truncated);
    Act(env, kRotateCcw);
    CHECK(!env.slot(0).began);
  }
  CHECK(env.slot(0).truncated);
  CHECK(!env.slot(0).terminated);
  CHECK(env.slot(0).steps() == 3);
  // The action of the next step is ignored: the next task begins, reward 0.
  CHECK(Act(env, kMoveForward) == 0.0);
  CHECK(env.slot(0).began);
  CHECK(env.slot(0).task == 1);
  CHECK(env.slot(0).steps() == 0);
  CHECK(env.slot(0).state() == tasks[1].start);
  CHECK(env.slot(0).prev_action == -1);
  CHECK(!env.slot(0).ended());
  // The suite's order without shuffling, then round again.
  for (int k = 0; k < 4; ++k) Act(env, kRotateCcw);
  CHECK(env.slot(0).task == 0);
}

TEST_CASE("NavEnv: the task order is seeded, each pass a permutation, environments take turns") {
  const dataset::Dataset d = testing::UShapeDataset();
  SamplerParams p;
  p.tasks_per_group = 20;
  Rng rng(3);
  const std::vector<Task> tasks = SampleTasks({&d}, {{0, {StateAt(d, 8, 0, 0)}, -1}}, 20, "g", p, rng);
  NavEnvSettings s = Settings(true);
  s.shuffle = true;
  s.episodes.max_steps = 1;
  auto order = [&](uint64_t seed) {
    NavEnv env({&d}, tasks, s, 4);
    env.Reset(seed);
    std::vector<int> seen;
    const std::vector<int64_t> turn(4, kRotateCcw);
    for (int k = 0; k < 20; ++k) {  // every other step begins 4 new episodes
      for (int e = 0; e < 4; ++e)
        if (env.slot(e).began) seen.push_back(env.slot(e).task);
      env.Step(turn.data());
    }
    return seen;
  };
  const std::vector<int> a = order(7), b = order(7), c = order(8);
  CHECK(a == b);
  CHECK(a != c);
  REQUIRE(a.size() == 40);
  CHECK(std::set<int>(a.begin(), a.begin() + 20).size() == 20);  // pass 0: every task once
  CHECK(std::set<int>(a.begin() + 20, a.end()).size() == 20);    // pass 1: again
  CHECK(std::vector<int>(a.begin(), a.begin() + 20) != std::vector<int>(a.begin() + 20, a.end()));
}

TEST_CASE("NavEnv: a bad action is refused naming the environment, before any moves") {
  const dataset::Dataset d = testing::LatticeDataset(6, 4);
  NavEnv env({&d}, {{0, StateAt(d, 0, 0, 0), StateAt(d, 5, 3, 0), "g", -1}}, Settings(true), 3);
  const std::vector<int64_t> bad = {kMoveForward, 7, kMoveForward};
  CHECK_THROWS_WITH(env.Step(bad.data()), Catch::Contains("action 7 for environment 1 is not in 0..6"));
  for (int e = 0; e < 3; ++e) CHECK(env.slot(e).steps() == 0);
  const std::vector<int64_t> negative = {-1, 0, 0};
  CHECK_THROWS_WITH(env.Step(negative.data()), Catch::Contains("action -1 for environment 0"));
  CHECK_THROWS_WITH(NavEnv({&d}, {{0, 0, 9999, "g", -1}}, Settings(true), 1),
                    Catch::Contains("task 0: start 0 or target 9999 is not a state of lattice"));
  CHECK_THROWS_WITH(NavEnv({&d}, {{0, 0, 5, "g", -1}}, Settings(true), 0), Catch::Contains("num_envs"));
}

TEST_CASE("NavEnv: following the expert's optimal actions succeeds within the fewest actions") {
  const dataset::Dataset d = testing::UShapeDataset();
  const std::vector<Task> all = TwoGoalTasks(d, 30, 5);
  for (bool stop : {true, false}) {
    NavEnv env({&d}, all, Settings(stop), 1);
    Rng pick(1);
    for (size_t t = 0; t < all.size(); ++t) {
      REQUIRE(env.slot(0).began);
      const int shortest = env.slot(0).episode.shortest_actions;
      while (!env.slot(0).ended()) {
        const uint8_t optimal = env.OptimalActions(0);
        REQUIRE(optimal != 0);
        std::vector<int> choices;
        for (int a = 0; a < kNumActions; ++a)
          if (optimal >> a & 1) choices.push_back(a);
        Act(env, choices[size_t(UniformInt(pick, int(choices.size())))]);
        CHECK(!env.slot(0).collided);
      }
      CHECK(env.slot(0).episode.success);
      CHECK(env.slot(0).steps() <= shortest + (stop ? 1 : 0));
      Act(env, kStop);  // begins the next task
    }
  }
}

TEST_CASE("NavEnv: the oracle's bench episodes replayed through it give the same records") {
  const dataset::Dataset d = testing::UShapeDataset();
  const std::vector<Task> tasks = TwoGoalTasks(d, 25, 9);
  for (bool stop : {true, false}) {
    EpisodeSettings es;
    es.stop = stop;
    auto oracle = MakeOraclePolicy({&d});
    const std::vector<EpisodeResult> bench = RunEpisodes({&d}, tasks, *oracle, es);
    NavEnvSettings s = Settings(stop);
    NavEnv env({&d}, tasks, s, 1);
    for (const EpisodeResult& b : bench) {
      for (int a : b.actions) Act(env, a);
      CHECK(env.slot(0).ended());
      testing::CheckSameEpisode(env.slot(0).episode, b);
      Act(env, kStop);
    }
  }
}

/// Prefers move_back, then move_left, then the rest: collides wherever back is blocked.
class BackFirst : public Policy {
 public:
  std::string name() const override { return "back first"; }
  std::vector<ActionProbabilities> Act(const std::vector<PolicyQuery>& q) override {
    return std::vector<ActionProbabilities>(q.size(), {0.1f, 0.4f, 0.3f, 0.05f, 0.05f, 0.05f, 0.05f});
  }
};

TEST_CASE("NavEnv: StepPreferences is bench's rule, the random walk's draws and collisions included") {
  const dataset::Dataset d = testing::UShapeDataset();
  const std::vector<Task> tasks = TwoGoalTasks(d, 20, 2);
  for (bool stop : {true, false})
    for (bool random : {true, false}) {
      INFO("stop " << stop << ", random " << random);
      EpisodeSettings es;
      es.stop = stop;
      es.seed = 11;
      std::unique_ptr<Policy> policy = random ? MakeRandomPolicy() : std::unique_ptr<Policy>(new BackFirst);
      const std::vector<EpisodeResult> bench = RunEpisodes({&d}, tasks, *policy, es);
      NavEnvSettings s = Settings(stop);
      s.episodes.seed = 11;
      NavEnv env({&d}, tasks, s, 1);
      int collisions = 0;
      for (const EpisodeResult& b : bench) {
        REQUIRE(env.slot(0).began);
        while (!env.slot(0).ended()) {
          const ActionProbabilities q = policy->Act({{0, env.slot(0).state(), b.task.target, -1, -1, 0, 0}})[0];
          env.StepPreferences(q.data(), policy->stochastic());
        }
        testing::CheckSameEpisode(env.slot(0).episode, b);
        collisions += env.slot(0).episode.collisions;
        const int64_t any = kStop;
        env.Step(&any);  // begins the next task
      }
      CHECK(collisions > 0);
    }
  NavEnv env({&d}, tasks, Settings(true), 2);
  const std::vector<float> bad = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  CHECK_THROWS_WITH(env.StepPreferences(bad.data(), false), Catch::Contains("the probabilities for environment 1 are all 0"));
  const std::vector<float> negative = {1, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0};
  CHECK_THROWS_WITH(env.StepPreferences(negative.data(), false),
                    Catch::Contains("probability -1 of action 1 for environment 0 is not a finite non-negative number"));
}

}  // namespace
}  // namespace mjnav::benchmark
