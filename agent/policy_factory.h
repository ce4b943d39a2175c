#pragma once
// The agents `mjnav bench --agent` scores, as the flag gives them, and the policies they act
// with: random, oracle, a learned agent of the registry (agent/agent_registry.h) as
// KIND:RUN_DIR[,RUN_DIR...] (one run per training seed), or torchscript:MODEL.pt[,...]. No torch
// here.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "agent/torchscript/torchscript_policy.h"
#include "benchmark/policy.h"
#include "benchmark/split.h"

namespace mjnav::agent {

struct AgentSpec {
  std::string label;              ///< as given to --agent
  std::string kind;               ///< random, oracle, torchscript or a registry name
  std::vector<std::string> runs;  ///< run folders (module files for torchscript); empty for random and oracle
};

/// "random, oracle, neonav:RUN_DIR[,RUN_DIR...], ..., torchscript:MODEL.pt[,MODEL.pt...]".
std::string AgentChoices();

/// Each --agent value, checked: a kind of the registry (or random, oracle, torchscript), runs
/// that hold a checkpoint, module files that exist. Fails naming the value.
std::vector<AgentSpec> ParseAgentSpecs(const std::vector<std::string>& agents);

/// The policy of `spec` for one of its runs (`run`; "" for random and oracle) on `scenes`;
/// `semantic_steps`: the oracle's, for the semantic suite. Fails naming the run when it is not
/// a run of spec.kind.
std::unique_ptr<benchmark::Policy> MakePolicy(const AgentSpec& spec, const std::string& run,
                                              const benchmark::SplitScenes& scenes, int semantic_steps,
                                              const TorchScriptLimits& torchscript);

/// What `mjnav probe-stop --agent` scores: "neonav, feature-distance, td-a3c, ..." (the
/// registry's actor-critic agents of target views).
std::string StopScorerChoices();

/// probe-stop's scorer of kind `kind` from run folder `run` on the datasets `files`: NeoNav's
/// policy, the feature-distance rule on a NeoNav run's encoder, or a baseline of target views.
/// Fails naming KIND:RUN for any other kind.
std::unique_ptr<benchmark::Policy> MakeStopScorer(const std::string& kind, const std::string& run,
                                                  const std::vector<std::filesystem::path>& files);

}  // namespace mjnav::agent
