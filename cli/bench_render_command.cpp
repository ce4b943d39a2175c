// mjnav bench-render: its flags to bench::BenchRender (bench/bench_render.h).

#include <memory>

#include "bench/bench_render.h"
#include "cli/commands.h"
#include "cli/validators.h"

namespace mjnav::cli {

void SetupBenchRenderCommand(CLI::App& app) {
  auto f = std::make_shared<bench::BenchRenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-render",
      "Time rendering every state of a default house: MuJoCo's naive defaults against mjnav's\n"
      "tiled, culled, parallel renderer, and the same house in --style flat, in the same run");
  cmd->add_option("--size", f->size, "image width and height in pixels")
      ->check(CLI::Range(16, 512))
      ->capture_default_str();
  cmd->add_option("--seed", f->seed, "seed of the house")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--jobs", f->jobs, "render threads for mjnav's renderer")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--naive-views", f->naive_views,
                  "views rendered the naive way (it is slow; the rate is what counts)")
      ->check(CLI::Range(16, 100000))
      ->capture_default_str();
  cmd->add_option("--catalog", f->catalog, "model catalog of the house")->capture_default_str();
  cmd->callback([f] { bench::BenchRender(*f); });
}

}  // namespace mjnav::cli
