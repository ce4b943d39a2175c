// The goal checker: its pairs, its training on features that encode place and heading, its
// threshold, and a NeoNav run that adds one (stage 3, --start-from, the policy's stop).

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "agent/common/checkpoint.h"
#include "agent/common/training_samples.h"
#include "agent/neonav/goal_checker.h"
#include "agent/neonav/neonav_policy.h"
#include "agent/neonav/neonav_run.h"
#include "agent/neonav/train.h"
#include "benchmark/scene_graph.h"
#include "benchmark/stop_probe.h"
#include "support/lattice_dataset.h"
#include "support/view_dataset.h"

namespace mjnav::agent {
namespace {

namespace fs = std::filesystem;

/// Features that say where a view is and which way it faces: Gaussian bumps of the position
/// around 16 centres, in the heading's quarter of 64 features, plus a little noise.
torch::Tensor PlaceFeatures(const dataset::Dataset& d) {
  torch::manual_seed(5);
  torch::Tensor f = 0.05 * torch::rand({d.num_states(), 64});
  for (int s = 0; s < d.num_states(); ++s) {
    const int h = int(std::lround(d.heading_deg[s] / 90.0)) % 4;
    for (int c = 0; c < 16; ++c) {
      const double cx = 0.25 + 0.75 * (c % 4), cy = 0.25 + 0.6 * (c / 4);
      const double r2 = std::pow(d.position[s].x() - cx, 2) + std::pow(d.position[s].y() - cy, 2);
      f[s][h * 16 + c] += std::exp(-r2 / (2 * 0.35 * 0.35));
    }
  }
  return f;
}

TEST_CASE("the checker's pairs: the region, the looking-alike states and the other near ones") {
  const dataset::Dataset d = testing::LatticeDataset(8, 6);
  const GoalCheckerScene s = MakeGoalCheckerScene(d, 4, 100, benchmark::GoalRegion{}, 2.5);
  REQUIRE(s.states == d.num_states());
  CHECK(s.views.size() == size_t(d.num_states()) * 4);
  CHECK(s.views[0] == 100);  // offset added; view 0 is the state itself
  const int g = 4 * (3 * 8 + 3);  // an inner node, heading 0
  CHECK(s.in_region[size_t(g)].size() == 13);
  for (const auto* list : {&s.in_region[size_t(g)], &s.looking_alike[size_t(g)], &s.near[size_t(g)]})
    CHECK(std::is_sorted(list->begin(), list->end()));
  for (int64_t x : s.looking_alike[size_t(g)]) {
    CHECK_FALSE(benchmark::InGoalRegion(d, int(x - 100), g, 1.0, 90.0));
    CHECK(d.heading_deg[size_t(x - 100)] == d.heading_deg[size_t(g)]);  // K = 4: the same heading, farther
  }
  for (int64_t x : s.near[size_t(g)]) {
    CHECK_FALSE(benchmark::InGoalRegion(d, int(x - 100), g, 1.0, 90.0));
    CHECK((d.position[size_t(x - 100)] - d.position[size_t(g)]).head<2>().norm() <= 2.5 + 1e-9);
  }
  // Its own node's other three headings are near, not alike.
  int same_node = 0;
  for (int64_t x : s.near[size_t(g)]) same_node += d.node[size_t(x - 100)] == d.node[size_t(g)];
  CHECK(same_node == 3);
}

TEST_CASE("the goal checker learns the region from place features and sets its threshold", "[torch]") {
  const dataset::Dataset d = testing::LatticeDataset(8, 6);
  const torch::Tensor f = PlaceFeatures(d);
  std::vector<GoalCheckerScene> scenes = {MakeGoalCheckerScene(d, 4, 0, benchmark::GoalRegion{})};
  LabelledPairs natural;
  Rng rng(2);
  AppendNaturalPairs(d, 4, 0, benchmark::GoalRegion{}, 40, 12, rng, natural);
  REQUIRE(natural.views.size() == natural.target.size() * 4);
  GoalCheckerTraining t;
  t.steps = 1500;
  t.batch = 128;
  t.lr = 3e-3;
  GoalChecker checker(64, 4, 32);
  const GoalCheckerReport f1 = TrainGoalChecker(checker, f, scenes, natural, 4, t, 0, false);
  CHECK(f1.auc >= 0.97);
  CHECK(f1.calibration_pairs == int64_t(natural.target.size()));
  CHECK(f1.threshold > 0.0);
  CHECK(f1.threshold < 1.0);
  CHECK(f1.precision >= 0.6);
  CHECK(f1.recall >= 0.6);

  // The probabilities the report was computed from: at the threshold, its precision and recall.
  const int64_t n = int64_t(natural.target.size());
  torch::Tensor p = GoalCheckerProbabilities(checker, f, torch::tensor(natural.views).reshape({n, 4}), torch::tensor(natural.target));
  int64_t tp = 0, fired = 0, positives = 0;
  for (int64_t i = 0; i < n; ++i) {
    const bool on = p[i].item<float>() >= f1.threshold;
    fired += on;
    tp += on && natural.in_region[size_t(i)];
    positives += natural.in_region[size_t(i)];
  }
  CHECK(double(tp) / double(fired) == Approx(f1.precision));
  CHECK(double(tp) / double(positives) == Approx(f1.recall));

  // Asking for a precision: the threshold rises to reach it (this checker can).
  t.min_precision = 0.95;
  GoalChecker strict(64, 4, 32);
  const GoalCheckerReport high = TrainGoalChecker(strict, f, scenes, natural, 4, t, 0, false);
  CHECK(high.precision >= 0.95);
  CHECK(high.threshold >= f1.threshold);
  CHECK(high.recall <= f1.recall + 1e-9);
}

TEST_CASE("a NeoNav run with a goal checker: stage 3, its name, and stop as the checker says", "[torch]") {
  fs::path dir = testing::SyntheticViewData("goal_checker");
  TrainOptions plain = testing::SyntheticTrainOptions(dir, "plain");
  plain.stage2_epochs = 5;
  const TrainReport from = Train(plain);

  TrainOptions o = testing::SyntheticTrainOptions(dir, "checked");
  o.stage2_epochs = 5;
  o.start_run = plain.out_dir;
  o.model.goal_checker = 32;
  o.model.act = "sample";
  o.checker_steps = 300;
  const TrainReport r = Train(o);
  CHECK(r.goal_checker);
  CHECK(r.stage1_epochs == from.stage1_epochs);  // the weights' history, not this call's work
  CHECK(r.stage2_epochs_here == 0);
  CHECK(r.checker_calibration == "its training houses (fewer than 8: none held out)");
  Json meta = ReadCheckpointMeta(dir / "checked" / "checkpoint.pt");
  CHECK(meta["stage"] == 3);
  CHECK(meta["epoch"] == 5);  // the plain run's; none trained again
  CHECK(meta["model"]["goal_checker"] == 32);
  CHECK(meta["goal_checker"]["threshold"].get<double>() == Approx(r.checker_threshold));

  // Every weight of stages 1 and 2 is the plain run's.
  LoadedRun a = LoadRun(dir / "plain"), b = LoadRun(dir / "checked");
  auto pa = a.heads->parameters(), pb = b.heads->parameters();
  REQUIRE(pa.size() == pb.size());
  for (size_t i = 0; i < pa.size(); ++i) CHECK(pa[i].equal(pb[i]));
  auto ea = a.encoder->parameters(), eb = b.encoder->parameters();
  for (size_t i = 0; i < ea.size(); ++i) CHECK(ea[i].equal(eb[i]));
  CHECK(b.checker);
  CHECK(b.checker_threshold == Approx(r.checker_threshold));

  auto policy = LoadNeoNavPolicy(dir / "checked", {dir / "data" / "grid.h5"});
  CHECK(policy->name() == "NeoNav+GC (sampled, cpu)");
  CHECK(policy->stochastic());
  auto faithful = LoadNeoNavPolicy(dir / "plain", {dir / "data" / "grid.h5"});
  CHECK(faithful->name() == "NeoNav (cpu)");
  CHECK_FALSE(faithful->stochastic());
  dataset::Dataset d = dataset::ReadDataset(dir / "data" / "grid.h5", false);
  std::vector<benchmark::PolicyQuery> queries;
  for (int s = 0; s < d.num_states(); ++s) queries.push_back({0, s, 5, -1});
  auto probs = policy->Act(queries), moves = faithful->Act(queries);
  auto scores = policy->StopScores(queries);
  REQUIRE(scores.size() == queries.size());
  int stops = 0;
  for (size_t i = 0; i < queries.size(); ++i) {
    const bool stop = scores[i] >= b.checker_threshold;
    stops += stop;
    if (stop) {
      CHECK(probs[i][kStop] == 1.0f);
      continue;
    }
    CHECK(probs[i][kStop] == 0.0f);
    // The moves keep the classifier's proportions.
    float sum = 0;
    for (int m = 0; m < kNumMoves; ++m) sum += moves[i][m];
    for (int m = 0; m < kNumMoves; ++m) CHECK(probs[i][m] == Approx(moves[i][m] / sum).margin(1e-5));
  }
  // The checker learned something of its one small scene: it stops at the target.
  CHECK(scores[5] >= b.checker_threshold);
  CHECK(stops < d.num_states() / 2);

  // --resume on a finished run changes nothing; more stage-2 epochs train the checker again.
  o.resume = true;
  Train(o);
  CHECK(ReadCheckpointMeta(dir / "checked" / "checkpoint.pt")["stage"] == 3);

  // A run to start from must have the same model, but for what this run adds.
  TrainOptions other = o;
  other.resume = false;
  other.out_dir = (dir / "other").string();
  other.model.prior = "standard";
  CHECK_THROWS_WITH(Train(other), Catch::Contains("--start-from") && Catch::Contains("model config field prior"));
  other.model.prior = "mop";
  other.encoder_run = plain.out_dir;
  CHECK_THROWS_WITH(Train(other), Catch::Contains("--encoder and --start-from: give one"));
}

TEST_CASE("a model config names its goal checker and sampling and reads them back and one without writes neither") {
  ModelConfig c = ModelConfig::Preset("cpu");
  CHECK_FALSE(c.ToJson().contains("goal_checker"));
  CHECK_FALSE(c.ToJson().contains("act"));
  c.generate = false;
  c.goal_checker = 128;
  c.act = "sample";
  CHECK(c.AgentName() == "NeoNav-NoGen+GC (sampled, cpu)");
  Json j = c.ToJson();
  ModelConfig back = ModelConfig::FromJson(JsonField(j, "config.json"));
  CHECK(back.FirstDifference(c).empty());
  c.goal = "label";
  CHECK_THROWS_WITH(c.Validate(), Catch::Contains("goal_checker: compares views with a target view"));
  c.goal = "view";
  c.act = "greedy";
  CHECK_THROWS_WITH(c.Validate(), Catch::Contains("act: 'greedy' (expected argmax or sample)"));
}

}  // namespace
}  // namespace mjnav::agent
