// mjnav bench: agents on a task suite of a split's scenes; results.json, tasks.json, the
// tables in the paper's layout, the success curves and trajectory maps. With --shard I/N (or in
// a Slurm array) it runs every N-th task and leaves shard.json for `mjnav bench merge`.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "agent/agent_registry.h"
#include "agent/policy_factory.h"
#include "benchmark/episodes.h"
#include "benchmark/split.h"
#include "benchmark/task_sampler.h"
#include "benchmark/tasks_file.h"
#include "cli/bench_results.h"
#include "cli/bench_shard.h"
#include "cli/commands.h"
#include "cli/file_digest.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/progress.h"
#include "core/shard.h"

namespace mjnav::cli {
namespace {

namespace fs = std::filesystem;

struct BenchFlags {
  BenchSettings s;
  std::string out, shard;
  std::string command;  // as given, for run_info.json
  bool suite_given = false;
  bool force = false;
  std::vector<std::string> agents;
  agent::TorchScriptLimits torchscript;  // not a setting of the results: shards may differ in it
};

void RunBench(BenchFlags f) {
  const auto started = std::chrono::steady_clock::now();
  const Shard shard = ResolveShard(f.shard, SlurmArrayEnvironment());
  std::vector<agent::AgentSpec> specs = agent::ParseAgentSpecs(f.agents);
  RefuseToReplace(f.out, "--out", f.force);
  MJNAV_CHECK(f.s.scene_dir.empty() || fs::is_directory(f.s.scene_dir),
              "--scene-dir " << f.s.scene_dir << ": no such folder (the folder of the scene folders the data was rendered from)");
  BenchSettings& s = f.s;
  s.Resolve();
  if (!s.tasks_file.empty()) {
    const std::string suite = benchmark::TasksFileSuite(s.tasks_file);
    MJNAV_CHECK(!f.suite_given || s.suite == suite,
                "--suite " << s.suite << ": " << s.tasks_file << " holds " << suite
                           << " tasks (--tasks runs the suite it was written for; drop --suite)");
    s.suite = suite;
  }
  const benchmark::Split split = benchmark::ReadSplit(s.split);
  const benchmark::SplitScenes scenes =
      benchmark::LoadSplitScenes(split, s.split, s.data, benchmark::ScenesOfSuite(s.suite));
  const std::vector<benchmark::Task> tasks = !s.tasks_file.empty()
                                                 ? benchmark::ReadTasksFile(s.tasks_file, scenes.names, scenes.pointers())
                                                 : benchmark::MakeSuite(s.suite, split, scenes, s.sampler);
  const bool semantic = s.suite == "semantic";
  // Every agent is built (its checkpoints loaded and checked) before anything is written.
  std::vector<std::vector<std::unique_ptr<benchmark::Policy>>> policies;
  for (const auto& spec : specs) {
    policies.emplace_back();
    for (const auto& run : spec.runs.empty() ? std::vector<std::string>{""} : spec.runs) {
      policies.back().push_back(agent::MakePolicy(spec, run, scenes, s.episodes.semantic_steps, f.torchscript));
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
  OutputDir out(f.out, "--out");
  const Json tasks_json = benchmark::TasksJson(tasks, scenes.names, scenes.pointers(), s.suite);
  WriteJsonFile(fs::path(f.out) / "tasks.json", tasks_json);

  // The full-budget episodes for the distance-threshold curve: stop off, --threshold-steps.
  const benchmark::EpisodeSettings full = s.FullBudgetEpisodes();

  std::vector<BenchAgent> agents;
  for (size_t a = 0; a < specs.size(); ++a) {
    const agent::AgentSpec& spec = specs[a];
    results::AgentEpisodes mine_of{"", spec.runs.empty() ? std::vector<std::string>{""} : spec.runs, {}, {}};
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
    WriteJsonFile(fs::path(f.out) / kBenchShardFile, BenchShardJson(shard, s, ShardTasksHash(f.out), scenes, agents,
                                                                    numbers, f.command, SecondsSince(started)));
    out.Keep();
    std::printf("wrote %s/: shard.json (%zu tasks of %zu) and tasks.json; join the %d shards with mjnav bench merge\n",
                f.out.c_str(), mine.size(), tasks.size(), shard.count);
    return;
  }
  const std::string md = WriteBenchResults(f.out, s, scenes, tasks, std::move(agents));
  Json info = BenchRunInfo(s, f.command, scenes, SecondsSince(started));
  // The module files run, by digest: which file gave the numbers (a module has no run folder).
  info["models"] = Json::array();
  for (const agent::AgentSpec& spec : specs)
    if (spec.kind == "torchscript")
      for (const std::string& run : spec.runs)
        info["models"].push_back({{"agent", spec.label}, {"file", fs::absolute(run).string()}, {"sha256", FileSha256(run)}});
  WriteJsonFile(fs::path(f.out) / "run_info.json", info);
  out.Keep();
  std::printf("%s", md.c_str());
  std::printf("wrote %s/: results.json, scores.json, tasks.json, table.md/.html/.tex/.csv, curve_steps.svg/.csv%s, maps/\n", f.out.c_str(),
              semantic ? "" : ", curve_threshold.svg/.csv");
}

}  // namespace

void SetupBenchCommand(CLI::App& app) {
  auto f = std::make_shared<BenchFlags>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Score agents on a task suite of a split (the paper's protocol): success rate and SPL per\n"
               "category or distance bin, results.json with every episode, curves and trajectory maps");
  // Required unless the merge subcommand is given (CLI11 would demand them there too).
  std::vector<CLI::Option*> required;
  required.push_back(cmd->add_option("--data", f->s.data, "folder of dataset files (required)"));
  required.push_back(cmd->add_option("--split", f->s.split, "split.json (required)"));
  required.push_back(cmd->add_option("--agent", f->agents,
                  "required: random, oracle, or KIND:RUN_DIR[,RUN_DIR...] with KIND " + agent::AgentNamesHelp(false) +
                      " (several runs = seeds), or torchscript:MODEL.pt[,MODEL.pt...] for a TorchScript module of your "
                      "own (README \"Bring your own agent\"); repeatable"));
  cmd->add_option("--suite", f->s.suite,
                  "cross-scene (target views in the test scenes by category), cross-target (novel target views "
                  "in the training scenes by actions from the nearest trained target), reversed (cross-scene "
                  "with start and target swapped), semantic (a category label as the goal)")
      ->check(CLI::IsMember(benchmark::SuiteNames()))
      ->capture_default_str();
  cmd->add_option("--stop", f->s.stop, "on: success iff stop inside the goal region; off: success on entering it")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_option("--tasks-per-group", f->s.sampler.tasks_per_group, "tasks per category or distance bin")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--novel-targets", f->s.sampler.novel_targets, "cross-target: novel target views over the five bins")
      ->check(CLI::Range(5, 100000))
      ->capture_default_str();
  cmd->add_option("--max-steps", f->s.episodes.max_steps, "actions per episode at most")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--success-distance", f->s.episodes.success_distance, "goal region radius, m")
      ->check(FiniteRange(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--success-angle", f->s.episodes.success_angle_deg, "goal region heading tolerance, degrees")
      ->check(FiniteRange(0.0, 180.0))
      ->capture_default_str();
  cmd->add_option("--goal-heading", f->s.goal_heading,
                  "strict: a heading less than --success-angle from the target's, as the NeoNav authors' code "
                  "(with 90: K = 4 the target's heading only, K = 6 0 and +-60, K = 12 0, +-30, +-60); inclusive: "
                  "at most --success-angle (K = 4 adds the two headings at right angles)")
      ->check(CLI::IsMember({"strict", "inclusive"}))
      ->capture_default_str();
  cmd->add_option("--semantic-steps", f->s.sampler.semantic_steps,
                  "semantic: success within this many actions of a view of the category (starts lie further)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--threshold-steps", f->s.threshold_steps, "steps of the success-vs-distance-threshold curve (stop off)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--maps", f->s.maps, "trajectory maps to draw (the first task of each group)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--scene-dir", f->s.scene_dir,
                  "folder of the scene folders the datasets were rendered from: trajectory maps draw their "
                  "real walls (scenes whose hash differs, and scans, show the lattice's blocked moves)");
  cmd->add_option("--seed", f->s.sampler.seed, "seed of the tasks and of stochastic agents")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--tasks", f->s.tasks_file,
                  "run the tasks of a tasks.json written by an earlier bench (its suite; checked against the "
                  "data's hashes)");
  cmd->add_option("--shard", f->shard,
                  "I/N: run only the tasks whose position in the suite is I modulo N (0-based) and write "
                  "shard.json for `mjnav bench merge`; in a Slurm array job it defaults to the task's place in "
                  "the array (SLURM_ARRAY_TASK_ID); 0/1 runs everything");
  cmd->add_option("--agent-timeout", f->torchscript.call_seconds,
                  "seconds one decision of a torchscript: agent may take (loading: at least 600); it runs in its "
                  "own process, stopped when it takes longer")
      ->check(FiniteRange(0.1, 86400.0))
      ->capture_default_str();
  cmd->add_option("--agent-memory-gb", f->torchscript.memory_gb,
                  "memory (GiB of address space) a torchscript: agent's process may take")
      ->check(FiniteRange(0.5, 4096.0))
      ->capture_default_str();
  required.push_back(cmd->add_option("--out", f->out, "results folder (required; refused when it holds anything, unless --force)"));
  AddForceFlag(*cmd, f->force, "an earlier bench's files in --out");
  SetupBenchMergeCommand(*cmd);
  cmd->callback([f, cmd, required] {
    if (cmd->got_subcommand("merge")) return;
    for (const CLI::Option* option : required)
      if (option->count() == 0) throw CLI::RequiredError(option->get_name());
    f->command = CommandLineOf(*cmd);
    f->suite_given = cmd->count("--suite") > 0;
    f->torchscript.executable = fs::read_symlink("/proc/self/exe").string();
    RunBench(*f);
  });
}

}  // namespace mjnav::cli
