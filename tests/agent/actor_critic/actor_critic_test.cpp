// The actor-critic baselines: the shaped reward and n-step returns by hand, the networks'
// shapes for both presets and K = 1, 4, 6, checkpoints that give the same outputs, batched
// decisions equal to one-at-a-time ones, behaviour cloning that overfits a small house (and RL
// that keeps it), RL alone reaching the optimal return, and resume equal to a straight run.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "agent/actor_critic/actor_critic_net.h"
#include "agent/actor_critic/actor_critic_train.h"
#include "agent/actor_critic/baseline_policy.h"
#include "agent/actor_critic/baseline_run.h"
#include "agent/actor_critic/training_envs.h"
#include "agent/agent_registry.h"
#include "agent/neonav/train.h"
#include "benchmark/episodes.h"
#include "benchmark/metrics.h"
#include "benchmark/scene_graph.h"
#include "dataset/native_format.h"
#include "support/lattice_dataset.h"
#include "support/view_dataset.h"

namespace mjnav::agent {
namespace {

namespace fs = std::filesystem;

TEST_CASE("n-step returns match a hand computation on a 3-step episode") {
  // One environment; its episode ends at the third step: no bootstrap through the end.
  auto r = DiscountedReturns({{1.0}, {2.0}, {3.0}}, {{0}, {0}, {1}}, {5.0}, 0.5);
  CHECK(r[2][0] == Approx(3.0));
  CHECK(r[1][0] == Approx(2.0 + 0.5 * 3.0));
  CHECK(r[0][0] == Approx(1.0 + 0.5 * 3.5));
  // Still running after the segment: V of the next state is bootstrapped.
  auto open = DiscountedReturns({{1.0}, {2.0}, {3.0}}, {{0}, {0}, {0}}, {5.0}, 0.5);
  CHECK(open[2][0] == Approx(3.0 + 0.5 * 5.0));
  CHECK(open[0][0] == Approx(1.0 + 0.5 * (2.0 + 0.5 * 5.5)));
  // An episode that ends at step 0 starts again: the later rewards are another episode's.
  auto two = DiscountedReturns({{1.0, 1.0}, {2.0, 2.0}}, {{1, 0}, {0, 0}}, {0.0, 4.0}, 1.0);
  CHECK(two[0][0] == Approx(1.0));
  CHECK(two[1][0] == Approx(2.0));
  CHECK(two[0][1] == Approx(7.0));
}

TEST_CASE("the shaped reward telescopes to the geodesic, the time penalty, collisions and the goal bonus") {
  dataset::Dataset d = testing::LatticeDataset(4, 1, {}, "chain");  // 4 nodes in a row, 4 headings
  const int target = 3 * 4 + 0;  // the last node, facing +x
  RewardSettings s;
  TrainingEnvs envs({&d}, {{target}}, s, 1);
  Rng rng(7);
  envs.Restart(rng);
  const EnvObservation start = envs.observation(0);
  CHECK(start.step == 0);
  CHECK(start.prev_action == -1);
  CHECK_FALSE(benchmark::InGoalRegion(d, start.state, target, 1.0, 90.0));  // starts outside the region
  const double geodesic = benchmark::GeodesicTo(d, d.node[target])[size_t(d.node[start.state])];
  // A collision first where there is one (the chain's ends block a move), then the expert.
  double total = 0;
  int actions = 0, collisions = 0;
  for (int a = 0; a < kNumMoves && collisions == 0; ++a)
    if (d.next[start.state][a] < 0) {
      StepOutcome o = envs.Step(0, a, rng);
      CHECK(o.collided);
      CHECK(o.reward == Approx(s.zeta + s.collision_reward));
      CHECK(envs.observation(0).state == start.state);  // the agent stays
      total += o.reward;
      ++actions;
      ++collisions;
    }
  for (;;) {
    const int a = envs.ExpertAction(0, rng);
    StepOutcome o = envs.Step(0, a, rng);
    total += o.reward;
    ++actions;
    if (o.done) {
      CHECK(a == kStop);
      CHECK(o.success);
      break;
    }
  }
  // The expert stops on entering the goal region, so it travels the geodesic less the region's
  // reach: the rewards add up to what the episode record says it travelled.
  auto finished = envs.TakeFinished();
  REQUIRE(finished.size() == 1);
  const auto& e = finished[0];
  CHECK(e.success);
  CHECK(e.collisions == collisions);
  CHECK(int(e.actions.size()) == actions);
  const double end_geodesic = benchmark::GeodesicTo(d, d.node[target])[size_t(d.node[e.states.back()])];
  CHECK(total == Approx(geodesic - end_geodesic + actions * s.zeta + collisions * s.collision_reward + s.success_reward));
  CHECK(e.geodesic_m == Approx(geodesic));
  // A stop outside the region ends the episode with no bonus; max_steps ends it too.
  RewardSettings brief;
  brief.max_steps = 2;
  TrainingEnvs short_envs({&d}, {{target}}, brief, 1);
  short_envs.Restart(rng);
  StepOutcome stop = short_envs.Step(0, kStop, rng);
  CHECK(stop.done);
  CHECK_FALSE(stop.success);
  CHECK(stop.reward == Approx(brief.zeta));
  short_envs.Step(0, kRotateCcw, rng);
  CHECK(short_envs.Step(0, kRotateCcw, rng).done);
  CHECK(short_envs.TakeFinished().size() == 2);
}

/// Every agent and preset with K = 1, 4 and 6: the output shapes, and a save/load that gives
/// the same outputs.
TEST_CASE("the networks have the documented shapes for both presets and K = 1, 4, 6", "[torch]") {
  for (const std::string& agent : AgentNames(true))
    for (const char* preset : {"cpu", "paper"})
      for (int k : {1, 4, 6}) {
        INFO(agent << " " << preset << " K=" << k);
        BaselineConfig c = BaselineConfig::Preset(agent, preset);
        c.views = k;
        // TD-Semantic takes the images (6 masks of 64 x 64) and a one-hot category.
        c.feature = c.TakesImages() ? 6 * 64 * 64 : std::string(preset) == "paper" ? 2048 : 256;
        c.scenes = {"a", "b"};
        torch::manual_seed(1);
        auto net = MakeActorCriticNet(c);
        const int64_t b = 3;
        AgentStep in;
        in.views = torch::randn({b, k, c.feature});
        in.target = c.TakesImages() ? torch::eye(5).narrow(0, 1, b) : torch::randn({b, c.feature});
        in.prev = torch::zeros({b, 7});
        in.head = torch::tensor(std::vector<int64_t>{0, 2, 1}, torch::kLong);
        torch::Tensor memory = torch::zeros({b, net->memory_size()});
        AgentOutput out = net->Step(in, memory);
        CHECK(out.logits.sizes() == torch::IntArrayRef({b, 7}));
        CHECK(out.value.sizes() == torch::IntArrayRef({b}));
        CHECK(out.memory.sizes() == torch::IntArrayRef({b, net->memory_size()}));
        CHECK(net->environment_model_parameters().empty() == (agent != "i2a"));
        // A second step with the memory the first left: TD-A3C's stack and the LSTM's state.
        AgentOutput again = net->Step(in, out.memory);
        CHECK(again.logits.sizes() == torch::IntArrayRef({b, 7}));
        if (agent == "gated-lstm-a3c" || agent == "td-semantic") CHECK_FALSE(again.logits.equal(out.logits));
        if (agent == "td-semantic") {
          CHECK(out.action_values.sizes() == torch::IntArrayRef({b, 7}));
          // The embeddings computed once per state give the same decision as the images.
          AgentStep embedded = in;
          embedded.views = net->EmbedViews(in.views.reshape({b * k, -1})).reshape({b, k, -1});
          embedded.embedded = true;
          CHECK(torch::allclose(net->Step(embedded, memory).logits, out.logits, 1e-5, 1e-5));
        }
        torch::serialize::OutputArchive archive;
        net->save(archive);
        std::ostringstream bytes;
        archive.save_to(bytes);
        torch::manual_seed(2);
        auto copy = MakeActorCriticNet(c);
        std::istringstream in_bytes(bytes.str());
        torch::serialize::InputArchive loaded;
        loaded.load_from(in_bytes);
        copy->load(loaded);
        CHECK(copy->Step(in, memory).logits.equal(out.logits));
      }
}

/// NeoNav's stage 1 on the synthetic house: the encoder every baseline of a test shares.
fs::path TrainEncoder(const fs::path& dir) {
  TrainOptions o = testing::SyntheticTrainOptions(dir, "encoder");
  o.stage2_epochs = 0;
  o.stop_label = "goal-region";
  o.threads = 1;
  Train(o);
  return dir / "encoder";
}

ActorCriticOptions Baseline(const fs::path& dir, const std::string& agent, const std::string& run) {
  ActorCriticOptions o;
  o.data_dir = (dir / "data").string();
  o.split_file = (dir / "split.json").string();
  o.out_dir = (dir / run).string();
  o.encoder_run = (dir / "encoder").string();
  o.agent = BaselineConfig::Preset(agent, "cpu");
  o.agent.views = 0;
  o.schedule = ActorCriticSchedule::For(agent, "cpu");
  o.schedule.model_updates = agent == "i2a" ? 150 : 0;
  o.schedule.chunk = 50;
  o.schedule.envs = 8;  // half the cpu schedule's: the tests' house is small
  o.seed = 1;
  o.threads = 1;  // ctest runs two cases at a time on two cores
  return o;
}

/// Every task of the split's two targets: from each state that reaches it, outside its goal region.
std::vector<benchmark::Task> TrainingHouseTasks(const dataset::Dataset& d) {
  std::vector<benchmark::Task> tasks;
  for (int target : {5, 30}) {
    std::vector<int> steps = benchmark::ActionsTo(d, target);
    for (int s = 0; s < d.num_states(); ++s)
      if (steps[s] > 0 && !benchmark::InGoalRegion(d, s, target, 1.0, 90.0)) tasks.push_back({0, s, target, "train", -1});
  }
  return tasks;
}

/// The trained run's success rate with stop from every start of the split's two targets.
benchmark::Scores ScoreOnTrainingHouse(const fs::path& dir, const std::string& run, const std::string& agent) {
  auto policy = LoadBaselinePolicy(dir / run, {dir / "data" / "grid.h5"}, agent);
  dataset::Dataset d = dataset::ReadDataset(dir / "data" / "grid.h5", false);
  std::vector<benchmark::Task> tasks = TrainingHouseTasks(d);
  benchmark::EpisodeSettings settings;
  settings.seed = 5;
  return benchmark::Score(benchmark::RunEpisodes({&d}, tasks, *policy, settings));
}

TEST_CASE("each actor-critic agent overfits a small house by behaviour cloning and RL keeps it", "[torch][slow]") {
  fs::path dir = testing::SyntheticViewData("ac_overfit");
  TrainEncoder(dir);
  for (const std::string agent : {"td-a3c", "gated-lstm-a3c", "i2a"}) {
    INFO(agent);
    ActorCriticOptions o = Baseline(dir, agent, agent);
    o.schedule.envs = 16;  // the cpu schedule's
    o.schedule.bc_updates = 600;
    o.schedule.updates = 1;  // one actor-critic update: close to behaviour cloning alone
    TrainActorCritic(o);
    // The latest weights (best.pt would be a chunk's best), after cloning and then after RL.
    fs::remove(dir / agent / "best.pt");
    benchmark::Scores bc = ScoreOnTrainingHouse(dir, agent, agent);
    // The goal region admits the target's heading only (K = 4, the authors' < 90 degrees), so a
    // start beside the target must turn before it stops: cloning alone gave TD-A3C 0.84 (0.95
    // with the inclusive region); the actor-critic phase below brings every agent to 0.95.
    CHECK(bc.success_rate >= 0.8);
    // The same run continued with the actor-critic phase, the supervised loss kept in.
    o.schedule.updates = 101;
    o.resume = true;
    ActorCriticReport r = TrainActorCritic(o);
    CHECK(r.best_success >= 0.9);
    fs::remove(dir / agent / "best.pt");
    benchmark::Scores rl = ScoreOnTrainingHouse(dir, agent, agent);
    CHECK(rl.success_rate >= 0.95);
    CHECK(rl.success_rate >= bc.success_rate - 0.02);
  }
}

TEST_CASE("actor-critic alone (TD-A3C-U) reaches the optimal return on a small house", "[torch][slow]") {
  fs::path dir = testing::SyntheticViewData("ac_optimal");
  TrainEncoder(dir);
  ActorCriticOptions o = Baseline(dir, "td-a3c-u", "run");
  o.schedule.envs = 16;
  // The goal region admits the target's heading only (K = 4, the authors' < 90 degrees): the
  // last turn must be learnt too, and 1200 updates gave 78% of the optimal return, 2000 89%.
  o.schedule.updates = 2000;
  o.schedule.ac_lr = 1e-3;  // RL alone, at the rate cloning gets
  ActorCriticReport r = TrainActorCritic(o);
  CHECK(r.best_success >= 0.9);
  // The optimal return of a task is Geo(start) + (L + 1) zeta + 10 (L fewest actions, then
  // stop); the agent's mean return is within 12% of the optimal mean (89% measured).
  auto policy = LoadBaselinePolicy(dir / "run", {dir / "data" / "grid.h5"}, "td-a3c-u");
  dataset::Dataset d = dataset::ReadDataset(dir / "data" / "grid.h5", false);
  RewardSettings s;
  double optimal = 0, achieved = 0;
  std::vector<benchmark::Task> tasks = TrainingHouseTasks(d);
  benchmark::EpisodeSettings settings;
  settings.seed = 3;
  auto episodes = benchmark::RunEpisodes({&d}, tasks, *policy, settings);
  for (const auto& e : episodes) {
    // The shortest way into the goal region, and what the agent's episode earned.
    std::vector<int> region;
    for (int x = 0; x < d.num_states(); ++x)
      if (benchmark::InGoalRegion(d, x, e.task.target, 1.0, 90.0)) region.push_back(x);
    const int into = benchmark::ActionsToAny(d, region)[e.task.start];
    const auto geo = benchmark::GeodesicTo(d, d.node[e.task.target]);
    // The best return: Geo(start) - Geo(a region state reached in `into` actions), at most
    // Geo(start); bounded above by the straight geodesic gain.
    optimal += geo[size_t(d.node[e.task.start])] + (into + 1) * s.zeta + s.success_reward;
    achieved += geo[size_t(d.node[e.task.start])] - geo[size_t(d.node[e.states.back()])] +
                double(e.actions.size()) * s.zeta + e.collisions * s.collision_reward + (e.success ? s.success_reward : 0.0);
  }
  INFO("achieved " << achieved << " of an optimal " << optimal);
  CHECK(achieved >= 0.88 * optimal);
}

TEST_CASE("a resumed actor-critic run ends with the same weights as one run straight through", "[torch]") {
  fs::path dir = testing::SyntheticViewData("ac_resume");
  TrainEncoder(dir);
  for (const std::string agent : {"gated-lstm-a3c", "i2a"}) {
    INFO(agent);
    ActorCriticOptions full = Baseline(dir, agent, agent + "_full");
    full.schedule.model_updates = agent == "i2a" ? 20 : 0;
    full.schedule.bc_updates = 30;
    full.schedule.updates = 40;
    full.schedule.chunk = 10;
    TrainActorCritic(full);
    ActorCriticOptions part = full;
    part.out_dir = (dir / (agent + "_part")).string();
    part.schedule.updates = 20;  // as if interrupted after two actor-critic chunks
    TrainActorCritic(part);
    part.schedule.updates = 40;
    part.resume = true;
    TrainActorCritic(part);
    for (const char* file : {"checkpoint.pt", "best.pt"}) {
      BaselineRun a = LoadBaselineCheckpoint(dir / (agent + "_full") / file);
      BaselineRun b = LoadBaselineCheckpoint(dir / (agent + "_part") / file);
      auto pa = a.net->parameters(), pb = b.net->parameters();
      REQUIRE(pa.size() == pb.size());
      for (size_t i = 0; i < pa.size(); ++i) CHECK(pa[i].equal(pb[i]));
    }
    // The log holds each update window once.
    std::ifstream log(dir / (agent + "_part") / "log.csv");
    std::ifstream straight(dir / (agent + "_full") / "log.csv");
    std::string a((std::istreambuf_iterator<char>(log)), {}), b((std::istreambuf_iterator<char>(straight)), {});
    CHECK(a == b);
  }
  // Resuming with another agent config or schedule names the field.
  ActorCriticOptions other = Baseline(dir, "gated-lstm-a3c", "gated-lstm-a3c_part");
  other.schedule.bc_updates = 30;
  other.schedule.chunk = 10;
  other.resume = true;
  other.agent.lstm = 64;
  CHECK_THROWS_WITH(TrainActorCritic(other), Catch::Contains("model config field lstm: 64 here, 128 there"));
  other.agent.lstm = 128;
  other.schedule.envs = 4;
  CHECK_THROWS_WITH(TrainActorCritic(other), Catch::Contains("option schedule"));
}

TEST_CASE("a trained baseline decides in batches as it does one episode at a time", "[torch]") {
  fs::path dir = testing::SyntheticViewData("ac_batched");
  TrainEncoder(dir);
  for (const std::string agent : {"td-a3c", "gated-lstm-a3c", "i2a"}) {
    INFO(agent);
    ActorCriticOptions o = Baseline(dir, agent, agent);
    o.schedule.model_updates = agent == "i2a" ? 10 : 0;
    o.schedule.bc_updates = 10;
    o.schedule.updates = 10;
    TrainActorCritic(o);
    auto batched = LoadBaselinePolicy(dir / agent, {dir / "data" / "grid.h5"}, agent);
    auto single = LoadBaselinePolicy(dir / agent, {dir / "data" / "grid.h5"}, agent);
    CHECK(batched->name().find(agent == "td-a3c" ? "TD-A3C (cpu)" : agent == "i2a" ? "I2A (cpu)" : "Gated-LSTM-A3C (cpu)") == 0);
    CHECK(batched->stochastic());
    CHECK_FALSE(batched->semantic_goals());
    // Three episodes over two steps: the memory of each stays its own.
    std::vector<benchmark::PolicyQuery> step0 = {{0, 1, 5, -1, -1, 0, 0}, {0, 17, 30, -1, -1, 1, 0}, {0, 40, 5, -1, -1, 2, 0}};
    std::vector<benchmark::PolicyQuery> step1 = {{0, 2, 5, 4, -1, 0, 1}, {0, 21, 30, 0, -1, 1, 1}, {0, 44, 5, 0, -1, 2, 1}};
    auto b0 = batched->Act(step0), b1 = batched->Act(step1);
    for (size_t i = 0; i < step0.size(); ++i) {
      auto s0 = single->Act({step0[i]}), s1 = single->Act({step1[i]});
      for (int a = 0; a < 7; ++a) {
        CHECK(s0[0][a] == Approx(b0[i][a]).margin(1e-5));
        CHECK(s1[0][a] == Approx(b1[i][a]).margin(1e-5));
      }
    }
    benchmark::PolicyQuery semantic = step0[0];
    semantic.goal_label = 1;
    CHECK_THROWS_WITH(batched->Act({semantic}), Catch::Contains("semantic goals need an agent trained on label goals"));
  }
  // A run of another agent, or a NeoNav run, is refused naming what it is.
  CHECK_THROWS_WITH(LoadBaselinePolicy(dir / "td-a3c", {dir / "data" / "grid.h5"}, "i2a"),
                    Catch::Contains("a run of td-a3c, not of i2a"));
  CHECK_THROWS_WITH(LoadBaselinePolicy(dir / "encoder", {dir / "data" / "grid.h5"}, "td-a3c"),
                    Catch::Contains("a run of neonav, not of td-a3c"));
  CHECK_THROWS_WITH(LoadBaselinePolicy(dir / "nothing", {dir / "data" / "grid.h5"}),
                    Catch::Contains("nothing: no best.pt or checkpoint.pt"));
  // An encoder run that is a baseline's, and --updates 0.
  ActorCriticOptions o = Baseline(dir, "td-a3c", "x");
  o.encoder_run = (dir / "td-a3c").string();
  CHECK_THROWS_WITH(TrainActorCritic(o), Catch::Contains("a checkpoint of td-a3c, not of NeoNav"));
  o = Baseline(dir, "td-a3c", "x");
  o.schedule.updates = 0;
  CHECK_THROWS_WITH(TrainActorCritic(o), Catch::Contains("--updates: 0"));
  CHECK_FALSE(fs::exists(dir / "x"));
}

/// A label goal's views on the synthetic house: the Couch is seen from state 5, the Table from 30.
std::vector<benchmark::Task> LabelTasks(const dataset::Dataset& d, int semantic_steps) {
  std::vector<benchmark::Task> tasks;
  for (int label : {0, 1}) {
    std::vector<int> nearest;
    std::vector<int> steps = benchmark::ActionsToAny(d, {label == 0 ? 5 : 30}, &nearest);
    for (int s = 0; s < d.num_states(); ++s)
      if (steps[s] > semantic_steps) tasks.push_back({0, s, nearest[size_t(s)], "train", label});
  }
  return tasks;
}

TEST_CASE("TD-Semantic's regression targets are half the cost-to-go differences, -1 for collisions and early stops") {
  dataset::Dataset d = testing::LatticeDataset(6, 1, {}, "line");  // 6 nodes along +x, 4 headings
  d.objects.resize(1);
  d.objects[0].id = 1;
  d.objects[0].category = "Couch";
  d.visibility = {{5 * 4, 1, 0.2f, {0, 0, 9, 9}, 1.0f, true}};  // seen from the last node, heading +x
  RewardSettings settings;
  settings.semantic_steps = 1;
  TrainingEnvs envs({&d}, settings, 64);
  Rng rng(3);
  envs.Restart(rng);
  // The goal region by hand: within one action of state 20; d = fewest actions into it.
  std::vector<int> near = benchmark::ActionsToAny(d, {20}), region;
  for (int s = 0; s < d.num_states(); ++s)
    if (near[s] >= 0 && near[s] <= 1) region.push_back(s);
  std::vector<int> cost = benchmark::ActionsToAny(d, region);
  int checked = 0;
  for (int e = 0; e < envs.size(); ++e) {
    const EnvObservation& o = envs.observation(e);
    CHECK(o.goal_label == 0);
    CHECK(o.target == 20);
    const auto values = envs.ActionValues(e);
    for (int a = 0; a < kNumMoves; ++a) {
      const int t = d.next[o.state][a];
      CHECK(values[size_t(a)] == Approx(t < 0 ? -1.0 : 0.5 * (cost[o.state] - cost[t])));
    }
    CHECK(values[kStop] == Approx(cost[o.state] == 0 ? 0.5 : -1.0));
    ++checked;
  }
  CHECK(checked == 64);
  // Stop inside the region succeeds; the expert's action there is stop.
  for (int i = 0; i < 200; ++i) {
    const int e = 0;
    if (cost[envs.observation(e).state] == 0) {
      CHECK(envs.ExpertAction(e, rng) == kStop);
      CHECK(envs.Step(e, kStop, rng).success);
      break;
    }
    envs.Step(e, envs.ExpertAction(e, rng), rng);
  }
  // A house without views of any label-goal category is refused.
  dataset::Dataset bare = testing::LatticeDataset(3, 1, {}, "bare");
  CHECK_THROWS_WITH(TrainingEnvs({&bare}, settings, 4), Catch::Contains("no training scene has target views of Couch"));
}

TEST_CASE("TD-Semantic overfits label goals on a small house by value regression and keeps it on its own episodes",
          "[torch][slow]") {
  fs::path dir = testing::SyntheticViewData("ac_semantic");
  ActorCriticOptions o = Baseline(dir, "td-semantic", "run");
  o.encoder_run.clear();  // its own convolutions
  o.modality = "depth";   // the synthetic house has no segmentation
  o.schedule.envs = 16;
  o.schedule.reward.semantic_steps = 1;
  o.schedule.bc_updates = 300;
  o.schedule.updates = 1;
  TrainActorCritic(o);
  fs::remove(dir / "run" / "best.pt");
  dataset::Dataset d = dataset::ReadDataset(dir / "data" / "grid.h5", false);
  std::vector<benchmark::Task> tasks = LabelTasks(d, 1);
  REQUIRE(tasks.size() > 20);
  benchmark::EpisodeSettings settings;
  settings.semantic_steps = 1;
  auto score = [&] {
    auto policy = LoadBaselinePolicy(dir / "run", {dir / "data" / "grid.h5"}, "td-semantic");
    CHECK(policy->name() == "TD-Semantic (depth, cpu)");
    CHECK(policy->semantic_goals());
    CHECK_FALSE(policy->view_goals());
    CHECK_FALSE(policy->stochastic());
    CHECK_THROWS_WITH(policy->Act({{0, 1, 5, -1, -1, 0, 0}}), Catch::Contains("takes a category label as the goal"));
    return benchmark::Score(benchmark::RunEpisodes({&d}, tasks, *policy, settings));
  };
  benchmark::Scores regression = score();
  CHECK(regression.success_rate >= 0.95);
  o.schedule.updates = 101;
  o.resume = true;
  ActorCriticReport r = TrainActorCritic(o);
  CHECK(r.best_success >= 0.9);
  fs::remove(dir / "run" / "best.pt");
  benchmark::Scores own = score();
  CHECK(own.success_rate >= 0.95);
  // A split whose training scenes show none of the label goals' categories is refused.
  fs::path bare = testing::SyntheticViewData("ac_semantic_bare", false);
  ActorCriticOptions no_labels = o;
  no_labels.data_dir = (bare / "data").string();
  no_labels.split_file = (bare / "split.json").string();
  no_labels.out_dir = (bare / "run").string();
  no_labels.resume = false;
  CHECK_THROWS_WITH(TrainActorCritic(no_labels),
                    Catch::Contains("split.json: no training scene has a view of Couch, Table, Refrigerator, Microwave, TV"));
  CHECK_FALSE(fs::exists(bare / "run"));
  // A shared encoder is refused: TD-Semantic learns its own.
  ActorCriticOptions shared = Baseline(dir, "td-semantic", "shared");
  CHECK_THROWS_WITH(TrainActorCritic(shared), Catch::Contains("--encoder: td-semantic learns its own convolutions"));
}

}  // namespace
}  // namespace mjnav::agent
