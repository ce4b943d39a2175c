// mjnav bench-scenes: its flags to bench::BenchScenes (bench/bench_scenes.h).

#include <memory>

#include "bench/bench_scenes.h"
#include "cli/commands.h"
#include "cli/validators.h"

namespace mjnav::cli {

void SetupBenchScenesCommand(CLI::App& app) {
  auto opt = std::make_shared<bench::BenchScenesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-scenes",
      "Time generating + compiling + gridding default houses (model cache warm), and the exact "
      "grid against a ray-fan grid in the same run");
  cmd->add_option("--houses", opt->houses, "houses to time")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--seed", opt->seed, "seed of the houses")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--catalog", opt->catalog, "catalog to build from")->capture_default_str();
  cmd->callback([opt] { bench::BenchScenes(*opt); });
}

}  // namespace mjnav::cli
