// Episode speed on the test scenes' graphs (bench/bench_env.h).

#include "bench/bench_env.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "agent/neonav/neonav_policy.h"
#include "benchmark/basic_policies.h"
#include "benchmark/episodes.h"
#include "benchmark/split.h"
#include "benchmark/task_sampler.h"
#include "core/error.h"
#include "core/progress.h"

namespace mjnav::bench {
namespace {

/// Runs the tasks in one batch, or one episode per call (the baseline); returns seconds and
/// adds the actions taken to `steps`.
double Time(const std::vector<const dataset::Dataset*>& scenes, const std::vector<benchmark::Task>& tasks,
            benchmark::Policy& policy, bool batched, int64_t* steps) {
  benchmark::EpisodeSettings settings;
  settings.stop = false;  // every episode runs its 100 steps unless it reaches the goal
  auto t0 = std::chrono::steady_clock::now();
  *steps = 0;
  if (batched) {
    for (const auto& e : benchmark::RunEpisodes(scenes, tasks, policy, settings)) *steps += int64_t(e.actions.size());
  } else {
    for (const auto& t : tasks)
      for (const auto& e : benchmark::RunEpisodes(scenes, {t}, policy, settings)) *steps += int64_t(e.actions.size());
  }
  return SecondsSince(t0);
}

}  // namespace

void BenchEnv(const BenchEnvOptions& f) {
  benchmark::Split split = benchmark::ReadSplit(f.split);
  const benchmark::SplitScenes test = benchmark::LoadTestScenes(split, f.split, f.data);
  const std::vector<const dataset::Dataset*> scenes = test.pointers();
  benchmark::SamplerParams params;
  params.tasks_per_group = (f.tasks + 4) / 5;
  std::vector<benchmark::Task> tasks = benchmark::CrossSceneSuite(scenes, params);
  tasks.resize(std::min<size_t>(tasks.size(), size_t(f.tasks)));
  std::vector<benchmark::Task> few(tasks.begin(), tasks.begin() + std::min<size_t>(tasks.size(), size_t(f.baseline_tasks)));

  auto random = benchmark::MakeRandomPolicy();
  int64_t steps = 0, few_steps = 0;
  double s = Time(scenes, tasks, *random, true, &steps);
  double b = Time(scenes, few, *random, false, &few_steps);
  std::printf("random: %zu episodes, %lld env steps in %.3f s = %.0f steps/s batched; one episode per call: "
              "%.0f steps/s (ratio %.1f)\n",
              tasks.size(), static_cast<long long>(steps), s, steps / s, few_steps / b, (steps / s) / (few_steps / b));
  if (!f.neonav.empty()) {
    auto t0 = std::chrono::steady_clock::now();
    auto policy = agent::LoadNeoNavPolicy(f.neonav, test.files);
    double load = SecondsSince(t0);
    double n = Time(scenes, tasks, *policy, true, &steps);
    double nb = Time(scenes, few, *policy, false, &few_steps);
    std::printf("neonav: %zu episodes (%lld steps) in %.2f s = %.0f episodes/s batched (plus %.2f s loading and "
                "encoding the views); one episode per call: %.1f episodes/s (ratio %.1f)\n",
                tasks.size(), static_cast<long long>(steps), n, tasks.size() / n, load, few.size() / nb,
                (tasks.size() / n) / (few.size() / nb));
  }
}


}  // namespace mjnav::bench
