// mjnav bench-train's part for the learned baselines: the real actor-critic loop
// (TrainActorCritic) on a synthetic lattice house, batched environments against one, and the
// trained policy's decisions batched against one at a time.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "agent/actor_critic/actor_critic_train.h"
#include "agent/actor_critic/baseline_config.h"
#include "agent/actor_critic/baseline_policy.h"
#include "agent/agent_registry.h"
#include "bench/bench_train.h"
#include "benchmark/split.h"
#include "core/nav_graph.h"
#include "core/rng.h"
#include "dataset/dataset.h"
#include "dataset/native_format.h"

namespace mjnav::bench {

using namespace mjnav::agent;

namespace fs = std::filesystem;

namespace {

/// A 10 x 10 lattice house with 4 headings and 64 x 64 views (depth bands by node and heading;
/// a Couch in the segmentation of the views facing the +x wall), two target views.
constexpr int kSide = 10;                      // nodes a side
constexpr int kStates = kSide * kSide * 4;     // 4 headings

void WriteBenchHouse(const fs::path& dir) {
  fs::create_directories(dir / "data");
  const int n = kSide;
  GridParams grid;
  NavGraph graph = BuildLatticeGraph(grid, {0, 0}, n, n, std::vector<uint8_t>(size_t(n * n), 1),
                                     [](const Eigen::Vector2d&, const Eigen::Vector2d&) { return true; });
  dataset::Dataset d;
  d.scene = "bench";
  d.scene_hash = "bench";
  d.width = d.height = 64;
  d.modalities = {false, true, true};
  dataset::FillStatesFromGraph(graph, d);
  d.has_view.assign(size_t(d.num_states()), 1);
  d.views = dataset::Views(d.num_states(), 64, 64, d.modalities);
  d.objects.resize(1);
  d.objects[0].id = 1;
  d.objects[0].category = d.objects[0].name = "Couch";
  for (int s = 0; s < d.num_states(); ++s) {
    const auto& node = graph.nodes()[size_t(graph.NodeOf(s))];
    const bool couch = graph.HeadingOf(s) == 0 && node.i >= n - 3;
    for (int p = 0; p < 4096; ++p) {
      d.views.depth[size_t(s) * 4096 + size_t(p)] = 0.5f + 0.3f * float(p / 1366 == 0 ? node.i : p / 1366 == 1 ? node.j : graph.HeadingOf(s));
      d.views.semantic[size_t(s) * 4096 + size_t(p)] = couch && p < 2048 ? 1 : dataset::kLabelStructure;
    }
    if (couch) d.visibility.push_back({s, 1, 0.5f, {0, 0, 63, 31}, 1.0f, true});
  }
  dataset::WriteDatasetFile(dir / "data" / "bench.h5", d);
  benchmark::Split split;
  split.train = {"bench"};
  split.scene_hash = {{"bench", "bench"}};
  split.targets["bench"] = {{d.visibility.front().state, 1, "Couch", d.name[size_t(d.visibility.front().state)]},
                            {0, 0, "Corner", d.name[0]}};
  benchmark::WriteSplit(dir / "split.json", split);
}

/// Actor-critic updates per second of `agent` at `preset` with `envs` environments.
ActorCriticReport TimeLoop(const fs::path& dir, const std::string& agent, const std::string& preset, int envs,
                           int64_t updates, const std::string& run) {
  ActorCriticOptions o;
  o.data_dir = (dir / "data").string();
  o.split_file = (dir / "split.json").string();
  o.out_dir = (dir / run).string();
  o.agent = BaselineConfig::Preset(agent, preset);
  o.agent.views = 4;
  o.schedule = ActorCriticSchedule::For(agent, preset == "paper" ? "paper" : "cpu");
  o.schedule.model_updates = 0;
  o.schedule.bc_updates = 0;
  o.schedule.updates = updates;
  o.schedule.chunk = updates;
  o.schedule.envs = envs;
  return TrainActorCritic(o);
}

/// Decisions per second of the trained run: `batch` episodes per call.
double DecisionRate(const fs::path& run, const fs::path& data, int batch, double seconds) {
  auto policy = LoadBaselinePolicy(run, {data});
  std::vector<benchmark::PolicyQuery> queries;
  for (int i = 0; i < batch; ++i) {
    benchmark::PolicyQuery q;
    q.state = (i * 37) % kStates;
    q.target = 0;
    q.goal_label = policy->semantic_goals() ? 0 : -1;
    q.episode = i;
    queries.push_back(q);
  }
  int64_t decisions = 0;
  auto t0 = std::chrono::steady_clock::now();
  double elapsed = 0;
  for (int step = 0; elapsed < seconds || step < 2; ++step) {
    for (auto& q : queries) {
      q.step = step;
      q.prev_action = step == 0 ? -1 : kRotateCcw;
    }
    policy->Act(queries);
    decisions += batch;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return double(decisions) / elapsed;
}

}  // namespace

void BenchBaselines(const BenchTrainOptions& o) {
  const fs::path dir = fs::temp_directory_path() / ("mjnav_bench_baselines_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  WriteBenchHouse(dir);
  std::printf("\nlearned baselines on a 10 x 10 lattice house (400 states, K = 4), random frozen features, "
              "10 unrolled steps per update:\n");
  std::fflush(stdout);
  for (const char* preset : {"cpu", "paper"}) {
    if (o.preset != "all" && o.preset != preset) continue;
    for (const std::string& agent : AgentNames(true)) {
      if (!o.agents.empty() && std::find(o.agents.begin(), o.agents.end(), agent) == o.agents.end()) continue;
      const ActorCriticSchedule s = ActorCriticSchedule::For(agent, preset == std::string("paper") ? "paper" : "cpu");
      const int64_t updates = std::max<int64_t>(5, int64_t(o.seconds * (preset == std::string("paper") ? 4 : 15)));
      const std::string run = agent + "_" + preset;
      ActorCriticReport batched = TimeLoop(dir, agent, preset, s.envs, updates, run);
      ActorCriticReport single = TimeLoop(dir, agent, preset, 1, updates, run + "_1");
      const double steps = batched.updates_per_second * s.envs * s.unroll, one = single.updates_per_second * s.unroll;
      const double big = DecisionRate(dir / run, dir / "data" / "bench.h5", 1024, o.seconds);
      const double small = DecisionRate(dir / run, dir / "data" / "bench.h5", 1, o.seconds);
      std::printf("%-15s %-5s loop: %.1f updates/s with %d environments = %.0f env steps/s; 1 environment: %.0f "
                  "env steps/s (ratio %.1f)\n",
                  agent.c_str(), preset, batched.updates_per_second, s.envs, steps, one, steps / one);
      std::printf("%-15s %-5s inference: %.0f decisions/s batched by 1024, %.0f one at a time (ratio %.1f)\n",
                  agent.c_str(), preset, big, small, big / small);
      if (std::string(preset) == "paper")
        std::printf("%-15s paper schedule: %lld + %lld updates of %d x %d at this rate: %.1f h\n", agent.c_str(),
                    static_cast<long long>(s.bc_updates), static_cast<long long>(s.updates), s.envs, s.unroll,
                    double(s.bc_updates + s.updates) / batched.updates_per_second / 3600);
      std::fflush(stdout);
    }
  }
  fs::remove_all(dir);
}

}  // namespace mjnav::bench
