// mjnav probe-stop: does an agent know it has arrived? Every state that reaches each goal, as
// an episode's first step (benchmark/stop_probe.h): stop recall and precision of its first
// choice, and the ROC AUC of its stop score beside the training-free feature-distance rule.

#include <algorithm>
#include <cstdio>
#include <memory>

#include "agent/neonav/feature_distance.h"
#include "agent/policy_factory.h"
#include "benchmark/split.h"
#include "benchmark/stop_probe.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/rng.h"

namespace mjnav::cli {
namespace {

namespace fs = std::filesystem;

struct ProbeFlags {
  std::string agent, data, split, targets = "trained", goal_heading = "strict", out;
  int per_scene = 30, max_actions = 0;
  uint64_t seed = 0;
  bool force = false;
};

Json ResultJson(const benchmark::StopProbeResult& r) {
  return {{"pairs", r.states}, {"in_region", r.in_region}, {"base_rate", r.base_rate()}, {"stops", r.stops},
          {"stops_inside", r.stops_inside}, {"recall", r.recall()}, {"precision", r.precision()}, {"auc", r.auc}};
}

void PrintRow(const std::string& name, const benchmark::StopProbeResult& r, bool decides) {
  if (decides)
    std::printf("%-36s %8lld %9.1f %10.1f %12.1f %7.3f\n", name.c_str(), static_cast<long long>(r.states),
                100 * r.base_rate(), 100 * r.recall(), 100 * r.precision(), r.auc);
  else
    std::printf("%-36s %8lld %9.1f %10s %12s %7.3f\n", name.c_str(), static_cast<long long>(r.states),
                100 * r.base_rate(), "-", "-", r.auc);
}

void RunProbe(const ProbeFlags& f) {
  if (!f.out.empty()) RefuseToReplace(f.out, "--out", f.force);
  const size_t colon = f.agent.find(':');
  MJNAV_CHECK(colon != std::string::npos && colon > 0 && colon + 1 < f.agent.size(),
              "--agent " << f.agent << ": expected KIND:RUN_DIR (neonav, feature-distance or a baseline)");
  const std::string kind = f.agent.substr(0, colon), run = f.agent.substr(colon + 1);
  const benchmark::Split split = benchmark::ReadSplit(f.split);
  const auto part = f.targets == "test" ? benchmark::SplitPart::kTest : benchmark::SplitPart::kTrain;
  const benchmark::SplitScenes scenes = benchmark::LoadSplitScenes(split, f.split, f.data, part);
  const std::vector<benchmark::StopProbeGoal> goals =
      benchmark::ProbeGoals(split, f.split, scenes, f.targets, f.per_scene, f.seed);
  benchmark::StopProbeOptions o;
  o.region.heading = benchmark::ParseHeadingTest(f.goal_heading, "--goal-heading");
  o.max_actions = f.max_actions;
  auto policy = agent::MakeStopScorer(kind, run, scenes.files);
  const benchmark::StopProbeResult r = benchmark::ProbeStop(*policy, scenes.pointers(), goals, o);
  std::printf("stop probe: %zu %s targets in %zu scenes, every state that reaches them%s\n", goals.size(),
              f.targets.c_str(), scenes.names.size(),
              f.max_actions > 0 ? (" within " + std::to_string(f.max_actions) + " actions").c_str() : "");
  std::printf("%-36s %8s %9s %10s %12s %7s\n", "scorer", "pairs", "region %", "recall %", "precision %", "AUC");
  const bool decides = kind != "feature-distance";
  PrintRow(policy->name(), r, decides);
  Json j = {{"agent", f.agent}, {"name", policy->name()}, {"targets", f.targets}, {"goals", int64_t(goals.size())},
            {"goal_heading", f.goal_heading}, {"max_actions", f.max_actions}, {"probe", ResultJson(r)}};
  if (kind == "neonav") {  // the training-free rule on the same encoder, beside it
    auto rule = agent::LoadFeatureDistanceScorer(run, scenes.files);
    const benchmark::StopProbeResult d = benchmark::ProbeStop(*rule, scenes.pointers(), goals, o);
    PrintRow(rule->name(), d, false);
    j["feature_distance"] = ResultJson(d);
  }
  std::printf("recall: in-region states where stop is the first choice; precision: of the states where it is, "
              "those in the region; AUC: the stop score ranking in-region states first\n");
  if (!f.out.empty()) {
    // As `split make`: a folder it had to create goes again if writing fails.
    const fs::path parent = fs::path(f.out).parent_path();
    OutputDir out(parent.empty() ? fs::path(".") : parent, "--out");
    WriteJsonFile(f.out, j);
    out.Keep();
    std::printf("wrote %s\n", f.out.c_str());
  }
}

}  // namespace

void SetupProbeStopCommand(CLI::App& app) {
  auto f = std::make_shared<ProbeFlags>();
  CLI::App* cmd = app.add_subcommand(
      "probe-stop",
      "Does an agent know it has arrived? Gives it every state that can reach each target as an\n"
      "episode's first step and counts where stop is its first choice, inside and outside the goal\n"
      "region (docs/PROTOCOL.md, \"Learning to stop\"). For a NeoNav run, the training-free rule\n"
      "(distance of the front view's encoder feature to the target's) is scored beside it");
  cmd->add_option("--agent", f->agent,
                  "required: KIND:RUN_DIR with KIND " + agent::StopScorerChoices() +
                      " (feature-distance: a NeoNav run's encoder; the baselines of target views)")
      ->required();
  cmd->add_option("--data", f->data, "required: folder of dataset files")->required();
  cmd->add_option("--split", f->split, "required: the split file")->required();
  cmd->add_option("--targets", f->targets,
                  "trained (the split's training targets: the memorisation case), novel (other target views of the "
                  "training scenes) or test (target views of the test scenes)")
      ->check(CLI::IsMember({"trained", "novel", "test"}))
      ->capture_default_str();
  cmd->add_option("--per-scene", f->per_scene, "novel and test: target views per scene (seeded)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--max-actions", f->max_actions, "only states within this many actions of the target (0: all)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--goal-heading", f->goal_heading, "the goal region's heading test: strict or inclusive (as bench)")
      ->check(CLI::IsMember({"strict", "inclusive"}))
      ->capture_default_str();
  cmd->add_option("--seed", f->seed, "seed of the novel and test targets")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--out", f->out, "also write the figures to this JSON file");
  AddForceFlag(*cmd, f->force, "an existing --out file");
  cmd->callback([f] { RunProbe(*f); });
}

}  // namespace mjnav::cli
