// mjnav bench: agents on a task suite of a split's scenes (results/bench_run.h); the flags, the
// agents' policies (agent/policy_factory.h) and one call.

#include <chrono>
#include <filesystem>
#include <memory>

#include "agent/agent_registry.h"
#include "agent/policy_factory.h"
#include "benchmark/task_sampler.h"
#include "cli/commands.h"
#include "cli/file_digest.h"
#include "cli/validators.h"
#include "core/json_io.h"
#include "core/shard.h"
#include "results/bench_run.h"

namespace mjnav::cli {
namespace {

namespace fs = std::filesystem;

struct BenchFlags {
  results::BenchSettings s;
  std::string out, shard;
  std::string command;  // as given, for run_info.json
  bool suite_given = false;
  bool force = false;
  std::vector<std::string> agents;
  agent::TorchScriptLimits torchscript;  // not a setting of the results: shards may differ in it
};

void RunBenchCommand(BenchFlags f) {
  results::BenchRunOptions o;
  o.started = std::chrono::steady_clock::now();
  o.shard = ResolveShard(f.shard, SlurmArrayEnvironment());
  const std::vector<agent::AgentSpec> specs = agent::ParseAgentSpecs(f.agents);
  std::vector<results::BenchAgentSource> sources;
  for (const agent::AgentSpec& spec : specs) {
    const agent::TorchScriptLimits limits = f.torchscript;
    const int semantic_steps = f.s.sampler.semantic_steps;
    sources.push_back({spec.label, spec.runs.empty() ? std::vector<std::string>{""} : spec.runs,
                       [spec, limits, semantic_steps](const std::string& run, const benchmark::SplitScenes& scenes) {
                         return agent::MakePolicy(spec, run, scenes, semantic_steps, limits);
                       }});
    // The module files run, by digest: which file gave the numbers (a module has no run folder).
    if (spec.kind == "torchscript")
      for (const std::string& run : spec.runs)
        o.models.push_back({{"agent", spec.label}, {"file", fs::absolute(run).string()}, {"sha256", FileSha256(run)}});
  }
  o.s = f.s;
  o.out = f.out;
  o.command = f.command;
  o.suite_given = f.suite_given;
  o.force = f.force;
  results::RunBench(o, sources);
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
                  "with start and target swapped), semantic (a category label as the goal), trained (the split's "
                  "trained target views in the training scenes: the memorisation case)")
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
  cmd->add_option("--success-distance", f->s.episodes.region.radius_m, "goal region radius, m")
      ->check(FiniteRange(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--success-angle", f->s.episodes.region.angle_deg, "goal region heading tolerance, degrees")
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
    RunBenchCommand(*f);
  });
}

}  // namespace mjnav::cli
