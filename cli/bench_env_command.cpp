// mjnav bench-env: its flags to bench::BenchEnv (bench/bench_env.h).

#include <memory>

#include "bench/bench_env.h"
#include "cli/commands.h"

namespace mjnav::cli {

void SetupBenchEnvCommand(CLI::App& app) {
  auto f = std::make_shared<bench::BenchEnvOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-env", "Time episodes on the test scenes' graphs: env steps/s with the random agent and\n"
                   "NeoNav episodes/s, batched against one episode per policy call");
  cmd->add_option("--data", f->data, "folder of dataset files")->required();
  cmd->add_option("--split", f->split, "split.json (its test scenes are used)")->required();
  cmd->add_option("--neonav", f->neonav, "a NeoNav run folder to time as well");
  cmd->add_option("--tasks", f->tasks, "episodes (cross-scene tasks, stop off, 100 steps at most)")
      ->check(CLI::Range(5, 10000000))
      ->capture_default_str();
  cmd->add_option("--baseline-tasks", f->baseline_tasks, "episodes run one per call for the baseline")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->callback([f] { bench::BenchEnv(*f); });
}

}  // namespace mjnav::cli
