#include "agent/policy_factory.h"

#include <filesystem>
#include <sstream>

#include "agent/actor_critic/baseline_policy.h"
#include "agent/agent_registry.h"
#include "agent/neonav/feature_distance.h"
#include "agent/neonav/neonav_policy.h"
#include "benchmark/basic_policies.h"
#include "core/error.h"

namespace mjnav::agent {

namespace fs = std::filesystem;

std::string AgentChoices() {
  std::string s = "random, oracle";
  for (const auto& k : AgentNames()) s += ", " + k + ":RUN_DIR[,RUN_DIR...]";
  return s + ", torchscript:MODEL.pt[,MODEL.pt...]";
}

std::vector<AgentSpec> ParseAgentSpecs(const std::vector<std::string>& agents) {
  MJNAV_CHECK(!agents.empty(), "--agent: give at least one (" << AgentChoices() << ")");
  std::vector<AgentSpec> specs;
  for (const auto& a : agents) {
    if (a == "random" || a == "oracle") {
      specs.push_back({a, a, {}});
      continue;
    }
    const size_t colon = a.find(':');
    const std::string kind = a.substr(0, colon);
    const AgentEntry* row = FindAgent(kind);
    MJNAV_CHECK(colon != std::string::npos && colon + 1 < a.size() && (kind == "torchscript" || row),
                "--agent " << a << ": expected " << AgentChoices());
    AgentSpec s{a, kind, {}};
    std::stringstream in(a.substr(colon + 1));
    for (std::string run; std::getline(in, run, ',');) {
      if (kind == "torchscript") {
        MJNAV_CHECK(fs::is_regular_file(run), "--agent " << a << ": " << run << ": no such file (a TorchScript module)");
        s.runs.push_back(run);
        continue;
      }
      // NeoNav acts with its last checkpoint; an actor-critic agent with its best, else its last.
      const bool trained = !row->actor_critic ? fs::exists(fs::path(run) / "checkpoint.pt")
                                              : fs::exists(fs::path(run) / "best.pt") || fs::exists(fs::path(run) / "checkpoint.pt");
      MJNAV_CHECK(trained, "--agent " << a << ": " << run << ": no checkpoint.pt");
      s.runs.push_back(run);
    }
    specs.push_back(s);
  }
  return specs;
}

std::unique_ptr<benchmark::Policy> MakePolicy(const AgentSpec& spec, const std::string& run,
                                              const benchmark::SplitScenes& scenes, int semantic_steps,
                                              const TorchScriptLimits& torchscript) {
  if (spec.kind == "random") return benchmark::MakeRandomPolicy();
  if (spec.kind == "oracle") return benchmark::MakeOraclePolicy(scenes.pointers(), semantic_steps);
  if (spec.kind == "torchscript") return LoadTorchScriptPolicy(run, scenes.files, "cpu", torchscript);
  const AgentEntry& row = AgentNamed(spec.kind, "--agent " + spec.label);
  if (row.actor_critic) return LoadBaselinePolicy(run, scenes.files, spec.kind);
  // NeoNav's runs read back the same whatever their goal: the kind given must say which.
  auto policy = LoadNeoNavPolicy(run, scenes.files);
  const bool label_goals = row.goal == GoalKind::kLabel;
  if (policy->semantic_goals() != label_goals) {
    std::string right;
    for (const AgentEntry& other : Agents())
      if (!other.actor_critic && (other.goal == GoalKind::kLabel) == policy->semantic_goals()) right = other.name;
    MJNAV_FAIL("--agent " << spec.label << ": " << run << " is " << policy->name() << " (give it as " << right << ":RUN)");
  }
  return policy;
}

namespace {

bool ScoredByStopProbe(const AgentEntry& row) { return row.actor_critic && row.goal == GoalKind::kView; }

}  // namespace

std::string StopScorerChoices() {
  std::string s = "neonav, feature-distance";
  for (const auto& a : Agents())
    if (ScoredByStopProbe(a)) s += ", " + a.name;
  return s;
}

std::unique_ptr<benchmark::Policy> MakeStopScorer(const std::string& kind, const std::string& run,
                                                  const std::vector<fs::path>& files) {
  if (kind == "neonav") return LoadNeoNavPolicy(run, files);
  if (kind == "feature-distance") return LoadFeatureDistanceScorer(run, files);
  const AgentEntry* row = FindAgent(kind);
  MJNAV_CHECK(row && ScoredByStopProbe(*row), "--agent " << kind << ":" << run << ": expected " << StopScorerChoices());
  return LoadBaselinePolicy(run, files, kind);
}

}  // namespace mjnav::agent
