// Training on a small synthetic dataset: it overfits, resuming equals running through, and bad
// checkpoints or a diverging loss stop with a clear message.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "agent/common/checkpoint.h"
#include "agent/common/training_samples.h"
#include "agent/neonav/imagine.h"
#include "agent/neonav/neonav_policy.h"
#include "agent/neonav/neonav_run.h"
#include "agent/neonav/train.h"
#include "benchmark/episodes.h"
#include "benchmark/scene_graph.h"
#include "benchmark/split.h"
#include "benchmark/task_sampler.h"
#include "dataset/native_format.h"
#include "support/lattice_dataset.h"
#include "support/view_dataset.h"

namespace mjnav::agent {
namespace {

namespace fs = std::filesystem;

TEST_CASE("a model of K views takes every (views per node / K)-th view, never the first K") {
  // 12 headings, 30 degrees apart, as AVD's locations have them.
  GridParams grid;
  grid.views = 12;
  std::vector<uint8_t> free(2 * 2, 1);
  NavGraph graph = BuildLatticeGraph(grid, {0, 0}, 2, 2, free,
                                     [](const Eigen::Vector2d&, const Eigen::Vector2d&) { return true; });
  dataset::Dataset d;
  d.scene = "twelve";
  dataset::FillStatesFromGraph(graph, d);
  const int s = 12 * 3 + 5;  // node 3, heading 150 degrees
  std::vector<int> six = NodeViews(d, s, 6);
  REQUIRE(six.size() == 6);
  for (int i = 0; i < 6; ++i) {
    CHECK(d.node[six[i]] == 3);
    CHECK(d.heading_deg[six[i]] == Approx(std::fmod(150.0 + 60.0 * i, 360.0)));
  }
  CHECK(NodeViews(d, s, 1) == std::vector<int>{s});  // FrontView
  CHECK(NodeViews(d, s, 12).size() == 12);
  CHECK_THROWS_WITH(NodeViews(d, s, 5), Catch::Contains("12 views per node cannot feed a model of 5 views"));
  CHECK_THROWS_WITH(CheckModelViews(d, 8, "data/twelve.h5"), Catch::Contains("data/twelve.h5: 12 views per node"));
}

TEST_CASE("stop is the label at the target view or in its whole goal region") {
  dataset::Dataset d = testing::LatticeDataset(6, 5);
  const int g = 4 * 14;  // an inner node, heading 0
  for (bool region : {false, true}) {
    SampleOptions o;
    o.stop_in_goal_region = region;
    Rng rng(1);
    int stops = 0;
    for (const auto& x : MakeTrainingSamples(d, 0, {g}, o, rng)) {
      const bool inside = benchmark::InGoalRegion(d, x.state, g, 1.0, 90.0);
      const bool stop = x.optimal == (1u << kStop);
      CHECK(stop == (region ? inside : x.state == g));
      if (stop) CHECK(x.next_view[kStop] == x.state);
      if (!stop) CHECK((x.optimal & (1u << kStop)) == 0);
      stops += stop;
    }
    // 13 nodes within 1 m at 0.5 m, 1 of 4 headings less than 90 deg from the target's.
    CHECK(stops == (region ? 13 : 1));
  }
}

TEST_CASE("NeoNav overfits a small scene to at least 95% action accuracy", "[torch]") {
  fs::path dir = testing::SyntheticViewData("overfit");
  TrainReport r = Train(testing::SyntheticTrainOptions(dir, "run"));
  CHECK(r.samples == 96);
  CHECK(r.stage1_epochs >= 1);
  CHECK(r.train_accuracy >= 0.95);
  CHECK(fs::exists(dir / "run" / "checkpoint.pt"));
  CHECK(fs::exists(dir / "run" / "log.csv"));
  Json meta = ReadCheckpointMeta(dir / "run" / "checkpoint.pt");
  CHECK(meta["stage"] == 2);
  CHECK(meta["epoch"] == 40);

  // The trained run as a benchmark policy: batched decisions equal one-at-a-time ones, and
  // they pick an optimal action on the training samples.
  auto policy = LoadNeoNavPolicy(dir / "run", {dir / "data" / "grid.h5"});
  dataset::Dataset d = dataset::ReadDataset(dir / "data" / "grid.h5", false);
  Rng rng(3);
  SampleOptions paper;
  paper.stop_in_goal_region = false;
  auto samples = MakeTrainingSamples(d, 0, {5, 30}, paper, rng);
  std::vector<benchmark::PolicyQuery> queries;
  for (const auto& x : samples) queries.push_back({0, x.state, x.target, x.prev_action});
  auto probs = policy->Act(queries);
  REQUIRE(probs.size() == samples.size());
  int correct = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    float sum = 0;
    for (float p : probs[i]) sum += p;
    CHECK(sum == Approx(1.0f).margin(1e-4));
    int best = int(std::max_element(probs[i].begin(), probs[i].end()) - probs[i].begin());
    correct += samples[i].IsOptimal(best);
  }
  // Fresh draws of the scene's samples, not the training set itself: 84% since OpenBLAS runs
  // single-threaded in training, at least 85% before (the floating-point path moves it).
  CHECK(correct >= 0.8 * samples.size());
  benchmark::PolicyQuery semantic = queries[7];
  semantic.goal_label = 0;
  CHECK_THROWS_WITH(policy->Act({semantic}), Catch::Contains("semantic goals need a model trained on label goals"));
  auto one = policy->Act({queries[7]});
  for (int a = 0; a < 7; ++a) CHECK(one[0][a] == Approx(probs[7][a]).margin(1e-5));
  CHECK_THROWS_WITH(LoadNeoNavPolicy(dir / "nothing", {dir / "data" / "grid.h5"}),
                    Catch::Contains("nothing: no checkpoint.pt"));
}

TEST_CASE("NeoNav-Semantic learns label goals, and label and view goals are not mixed", "[torch]") {
  fs::path dir = testing::SyntheticViewData("semantic");
  TrainOptions o = testing::SyntheticTrainOptions(dir, "run");
  o.model.goal = "label";
  o.model.labels = int(benchmark::SemanticCategories().size());
  o.semantic_steps = 1;  // the house is 4 x 3: stop within one action of a view
  o.stage2_epochs = 100;
  TrainReport r = Train(o);
  // Couch (label 0) from every state, Table (label 1) too: 2 x 48 samples.
  CHECK(r.samples == 96);
  CHECK(r.train_accuracy >= 0.9);
  auto policy = LoadNeoNavPolicy(dir / "run", {dir / "data" / "grid.h5"});
  CHECK(policy->name() == "NeoNav-Semantic (cpu)");
  CHECK(policy->semantic_goals());
  CHECK_FALSE(policy->view_goals());
  dataset::Dataset d = dataset::ReadDataset(dir / "data" / "grid.h5", false);
  std::vector<benchmark::Task> tasks;
  for (int label : {0, 1}) {
    const int view = label == 0 ? 5 : 30;
    std::vector<int> steps = benchmark::ActionsTo(d, view);
    for (int s = 0; s < d.num_states(); ++s)
      if (steps[s] > 1) tasks.push_back({0, s, view, "", label});  // outside the semantic goal region
  }
  REQUIRE(tasks.size() > 10);
  benchmark::EpisodeSettings settings;
  settings.semantic_steps = 1;
  auto episodes = benchmark::RunEpisodes({&d}, tasks, *policy, settings);
  int success = 0;
  for (const auto& e : episodes) success += e.success;
  CHECK(success >= 0.8 * double(episodes.size()));
  CHECK_THROWS_WITH(policy->Act({{0, 1, 5, -1, -1}}), Catch::Contains("takes a category label as the goal"));
  // A split whose training scenes show none of the semantic categories has no label goals.
  fs::path bare = testing::SyntheticViewData("semantic_bare", false);
  TrainOptions none = testing::SyntheticTrainOptions(bare, "run");
  none.model.goal = "label";
  CHECK_THROWS_WITH(Train(none), Catch::Contains("split.json: no training scene has a view of Couch, Table"));
  CHECK_FALSE(fs::exists(bare / "run"));
}

TEST_CASE("a resumed run ends with the same weights as one run straight through", "[torch]") {
  fs::path dir = testing::SyntheticViewData("resume");
  TrainOptions full = testing::SyntheticTrainOptions(dir, "full");
  full.stage2_epochs = 3;
  Train(full);
  TrainOptions part = testing::SyntheticTrainOptions(dir, "part");
  part.stage2_epochs = 1;  // as if interrupted after the first stage-2 epoch
  Train(part);
  part.stage2_epochs = 3;
  part.resume = true;
  Train(part);
  ModelConfig c = full.model;
  c.views = 4;
  c.in_channels = 2;
  Encoder ea(c.encoder, c.in_channels, c.feature), eb(c.encoder, c.in_channels, c.feature);
  NeoNavHeads ha(c), hb(c);
  LoadWeights(dir / "full" / "checkpoint.pt", ea, ha);
  LoadWeights(dir / "part" / "checkpoint.pt", eb, hb);
  auto pa = ha->parameters(), pb = hb->parameters();
  for (size_t i = 0; i < pa.size(); ++i) CHECK(pa[i].equal(pb[i]));
  auto qa = ea->parameters(), qb = eb->parameters();
  for (size_t i = 0; i < qa.size(); ++i) CHECK(qa[i].equal(qb[i]));
}

TEST_CASE("resuming with another config names the differing field", "[torch]") {
  fs::path dir = testing::SyntheticViewData("config");
  TrainOptions o = testing::SyntheticTrainOptions(dir, "run");
  o.stage1_epochs = 1;
  o.stage2_epochs = 1;
  Train(o);
  o.resume = true;
  o.model.prior = "standard";
  CHECK_THROWS_WITH(Train(o), Catch::Contains("checkpoint.pt: model config field prior: \"standard\" here, \"mop\" there"));
  o.model.prior = "mop";
  o.stage2_lr = 1e-2;
  CHECK_THROWS_WITH(Train(o), Catch::Contains("option stage2_lr"));
}

TEST_CASE("a loss that is not finite stops training and keeps the last good checkpoint", "[torch]") {
  fs::path dir = testing::SyntheticViewData("nan");
  TrainOptions o = testing::SyntheticTrainOptions(dir, "run");
  o.stage1_epochs = 1;
  o.stage2_epochs = 3;
  o.optimizer = "sgd";
  o.stage1_lr = 1e-3;
  o.stage2_lr = 1e30;
  CHECK_THROWS_WITH(Train(o), Catch::Contains("the loss is not finite") && Catch::Contains("keeps the last good epoch"));
  Json meta = ReadCheckpointMeta(dir / "run" / "checkpoint.pt");
  CHECK(meta["stage"] == 2);
  CHECK(meta["epoch"] == 0);  // stage 1 finished; no stage-2 epoch was saved
}

TEST_CASE("the full generator imagines a next image", "[torch]") {
  fs::path dir = testing::SyntheticViewData("imagine");
  TrainOptions o = testing::SyntheticTrainOptions(dir, "run");
  o.model.pixel_decoder = true;
  o.stage1_epochs = 2;
  o.stage2_epochs = 5;
  Train(o);
  ImaginedView v = Imagine(dir / "run", dir / "data" / "grid.h5", 0, 30);
  CHECK(v.imagined.size() == size_t(2 * 64 * 64));
  CHECK(v.current.size() == v.imagined.size());
  CHECK(v.real.size() == v.imagined.size());
  for (float x : v.imagined) REQUIRE((x >= 0 && x <= 1));
  o.model.pixel_decoder = false;
  o.out_dir = (dir / "plain").string();
  o.stage2_epochs = 1;
  Train(o);
  CHECK_THROWS_WITH(Imagine(dir / "plain", dir / "data" / "grid.h5", 0, 30), Catch::Contains("trained without --pixel-decoder"));
}

TEST_CASE("a file that is not a checkpoint fails naming it", "[torch]") {
  fs::path dir = testing::SyntheticViewData("badfile");
  fs::create_directories(dir / "run");
  std::ofstream(dir / "run" / "checkpoint.pt") << "not a torch archive";
  CHECK_THROWS_WITH(ReadCheckpointMeta(dir / "run" / "checkpoint.pt"), Catch::Contains("checkpoint.pt: cannot read the checkpoint"));
}

}  // namespace
}  // namespace mjnav::agent
