// mjnav split make: training and test scenes of a dataset folder, and the training target views.

#include <cstdio>
#include <map>
#include <memory>

#include "benchmark/split.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace mjnav::cli {
namespace {

struct SplitFlags {
  std::string data;
  benchmark::SplitParams params;
  std::string out;
  bool force = false;
};

void RunSplitMake(const SplitFlags& f) {
  RefuseToReplace(f.out, "--out", f.force);
  benchmark::Split split = benchmark::MakeSplit(f.data, f.params);
  const std::filesystem::path parent = std::filesystem::path(f.out).parent_path();
  OutputDir out(parent.empty() ? std::filesystem::path(".") : parent, "--out");
  benchmark::WriteSplit(f.out, split);
  out.Keep();
  std::printf("wrote %s: %zu train, %zu test scenes\n", f.out.c_str(), split.train.size(),
              split.test.size());
  for (const auto& [scene, views] : split.targets) {
    std::map<std::string, int> per_category;
    for (const auto& v : views) ++per_category[v.category];
    std::printf("  %s: %zu target views:", scene.c_str(), views.size());
    for (const auto& [c, n] : per_category) std::printf(" %s %d", c.c_str(), n);
    std::printf("\n");
  }
}

}  // namespace

void SetupSplitCommand(CLI::App& app) {
  CLI::App* split = app.add_subcommand("split", "Make train/test splits of a dataset folder");
  split->require_subcommand(1);
  auto f = std::make_shared<SplitFlags>();
  CLI::App* make = split->add_subcommand(
      "make",
      "Pick training and test scenes (seeded) and, per training scene, target views spread over\n"
      "the categories (Table, Exit, Couch, Refrigerator, Sink first) from the target-view candidates");
  make->add_option("DATA_DIR", f->data, "folder of dataset files (mjnav render)")->required();
  make->add_option("--train", f->params.train, "training scenes (0: a test-only split, for agents trained on another)")->check(CLI::Range(0, 100000))->capture_default_str();
  make->add_option("--test", f->params.test, "test scenes")->check(CLI::Range(0, 100000))->capture_default_str();
  make->add_option("--targets-per-scene", f->params.targets_per_scene, "target views per training scene")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  make->add_option("--seed", f->params.seed, "seed of the choice")->check(SeedNumber())->capture_default_str();
  make->add_option("--out", f->out, "the split file to write (JSON)")->required();
  AddForceFlag(*make, f->force, "an existing split file at --out");
  make->callback([f] { RunSplitMake(*f); });
}

}  // namespace mjnav::cli
