// mjnav bench-train: NeoNav's training and inference speed for both presets.

#include <memory>

#include "agent/actor_critic/baseline_config.h"
#include "agent/agent_registry.h"
#include "bench/bench_train.h"
#include "cli/commands.h"
#include "cli/validators.h"

namespace mjnav::cli {

void SetupBenchTrainCommand(CLI::App& app) {
  auto o = std::make_shared<bench::BenchTrainOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-train",
      "Time NeoNav and the learned baselines for the cpu and paper presets: NeoNav's stage-1 images/s,\n"
      "stage-2 samples/s on cached features (against encoding the images each step); the baselines'\n"
      "actor-critic updates/s and environment steps/s (against one environment); batched inference\n"
      "decisions/s (against one at a time), in the same run");
  cmd->add_option("--batch", o->batch, "training batch")->check(CLI::Range(1, 4096))->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "time per measurement")->check(FiniteRange(0.1, 600.0))->capture_default_str();
  cmd->add_option("--preset", o->preset, "cpu, paper or all")
      ->check(CLI::IsMember({"cpu", "paper", "all"}))
      ->capture_default_str();
  cmd->add_option("--agent", o->agents, "baselines to time (repeatable; default every one)")
      ->check(CLI::IsMember(agent::AgentNames(true)));
  cmd->add_option("--part", o->part, "neonav, baselines or all")
      ->check(CLI::IsMember({"neonav", "baselines", "all"}))
      ->capture_default_str();
  cmd->callback([o] {
    if (o->part != "baselines") bench::BenchTrain(*o);
    if (o->part != "neonav") bench::BenchBaselines(*o);
  });
}

}  // namespace mjnav::cli
