#include "results/bench_run.h"

#include <cstdio>

#include "benchmark/task_sampler.h"
#include "benchmark/tasks_file.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "results/bench_shard.h"

namespace mjnav::results {

namespace fs = std::filesystem;

BenchSuite LoadBenchSuite(BenchSettings& s, bool suite_given, bool with_views) {
  s.Resolve();
  if (!s.tasks_file.empty()) {
    const std::string suite = benchmark::TasksFileSuite(s.tasks_file);
    MJNAV_CHECK(!suite_given || s.suite == suite,
                "--suite " << s.suite << ": " << s.tasks_file << " holds " << suite
                           << " tasks (--tasks runs the suite it was written for; drop --suite)");
    s.suite = suite;
  }
  BenchSuite out;
  out.split = benchmark::ReadSplit(s.split);
  out.scenes = benchmark::LoadSplitScenes(out.split, s.split, s.data, benchmark::ScenesOfSuite(s.suite), with_views);
  out.tasks = !s.tasks_file.empty() ? benchmark::ReadTasksFile(s.tasks_file, out.scenes.names, out.scenes.pointers())
                                    : benchmark::MakeSuite(s.suite, out.split, out.scenes, s.sampler);
  return out;
}

void RunBench(BenchRunOptions o, const std::vector<BenchAgentSource>& sources) {
  const Shard& shard = o.shard;
  const auto started = o.started;
  RefuseToReplace(o.out, "--out", o.force);
  MJNAV_CHECK(o.s.scene_dir.empty() || fs::is_directory(o.s.scene_dir),
              "--scene-dir " << o.s.scene_dir << ": no such folder (the folder of the scene folders the data was rendered from)");
  BenchSettings& s = o.s;
  const BenchSuite suite = LoadBenchSuite(s, o.suite_given);
  const benchmark::SplitScenes& scenes = suite.scenes;
  const std::vector<benchmark::Task>& tasks = suite.tasks;
  const bool semantic = s.suite == "semantic";
  // Every agent is built (its checkpoints loaded and checked) before anything is written.
  std::vector<std::vector<std::unique_ptr<benchmark::Policy>>> policies;
  for (const auto& spec : sources) {
    policies.emplace_back();
    for (const auto& run : spec.runs) {
      policies.back().push_back(spec.make(run, scenes));
      const benchmark::Policy& policy = *policies.back().back();
      MJNAV_CHECK(!semantic || policy.semantic_goals(),
                  "--agent " << spec.label << ": " << policy.name()
                             << " takes target views as goals, not the semantic suite's category labels");
      MJNAV_CHECK(semantic || policy.view_goals(),
                  "--agent " << spec.label << ": " << policy.name() << " takes category labels as goals (--suite "
                             << "semantic), not the " << s.suite << " suite's target views");
    }
  }
  const std::vector<size_t> numbers = shard.Positions(tasks.size());
  std::vector<benchmark::Task> mine;
  for (size_t k : numbers) mine.push_back(tasks[k]);
  if (!shard.Whole())
    std::printf("bench shard %s (from %s): %zu of the suite's %zu tasks\n", shard.ToString().c_str(),
                shard.source.c_str(), mine.size(), tasks.size());
  OutputDir out(o.out, "--out");
  const Json tasks_json = benchmark::TasksJson(tasks, scenes.names, scenes.pointers(), s.suite);
  WriteJsonFile(fs::path(o.out) / "tasks.json", tasks_json);

  // The full-budget episodes for the distance-threshold curve: stop off, --threshold-steps.
  const benchmark::EpisodeSettings full = s.FullBudgetEpisodes();

  std::vector<BenchAgent> agents;
  for (size_t a = 0; a < sources.size(); ++a) {
    const BenchAgentSource& spec = sources[a];
    AgentEpisodes mine_of{"", spec.runs, {}, {}};
    for (size_t r = 0; r < mine_of.runs.size(); ++r) {
      const std::string& run = mine_of.runs[r];
      const std::unique_ptr<benchmark::Policy>& policy = policies[a][r];
      // Rows are named by what the runs are (NeoNav or an ablation); seeds of one agent agree.
      MJNAV_CHECK(run == mine_of.runs[0] || policy->name() == mine_of.agent,
                  "--agent " << spec.label << ": " << run << " is " << policy->name() << ", " << mine_of.runs[0]
                             << " is " << mine_of.agent << " (the runs of one agent are its training seeds)");
      mine_of.agent = policy->name();
      {
        ProgressBar bar(policy->name() + " " + s.suite, s.episodes.max_steps, "steps");
        mine_of.episodes.push_back(benchmark::RunEpisodes(scenes.pointers(), mine, *policy, s.episodes, &bar, numbers));
        bar.Finish();
      }
      if (!semantic) {
        ProgressBar bar(policy->name() + " threshold curve", full.max_steps, "steps");
        mine_of.full_budget.push_back(benchmark::RunEpisodes(scenes.pointers(), mine, *policy, full, &bar, numbers));
        bar.Finish();
      }
    }
    agents.push_back({spec.label, std::move(mine_of)});
  }
  if (!shard.Whole()) {
    WriteJsonFile(fs::path(o.out) / kBenchShardFile, BenchShardJson(shard, s, ShardTasksHash(o.out), scenes, agents,
                                                                    numbers, o.command, SecondsSince(started)));
    out.Keep();
    std::printf("wrote %s/: shard.json (%zu tasks of %zu) and tasks.json; join the %d shards with mjnav bench merge\n",
                o.out.c_str(), mine.size(), tasks.size(), shard.count);
    return;
  }
  const std::string md = WriteBenchResults(o.out, s, scenes, tasks, std::move(agents));
  Json info = BenchRunInfo(s, o.command, scenes, SecondsSince(started));
  info["models"] = o.models;
  WriteJsonFile(fs::path(o.out) / "run_info.json", info);
  out.Keep();
  std::printf("%s", md.c_str());
  std::printf("wrote %s/: results.json, scores.json, tasks.json, table.md/.html/.tex/.csv, curve_steps.svg/.csv%s, maps/\n", o.out.c_str(),
              semantic ? "" : ", curve_threshold.svg/.csv");
}

}  // namespace mjnav::results
