// mjnav bench-train: NeoNav's training and inference speed for both presets.

#include <memory>

#include "agent/bench_train.h"
#include "cli/commands.h"
#include "cli/validators.h"

namespace mjnav::cli {

void SetupBenchTrainCommand(CLI::App& app) {
  auto o = std::make_shared<agent::BenchTrainOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-train",
      "Time NeoNav for the cpu and paper presets: stage-1 images/s, stage-2 samples/s on cached\n"
      "features (against encoding the images each step), batched inference decisions/s (against\n"
      "one at a time), in the same run");
  cmd->add_option("--batch", o->batch, "training batch")->check(CLI::Range(1, 4096))->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "time per measurement")->check(FiniteRange(0.1, 600.0))->capture_default_str();
  cmd->callback([o] { agent::BenchTrain(*o); });
}

}  // namespace mjnav::cli
