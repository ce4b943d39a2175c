#pragma once
// A trained baseline's checkpoint (torch): the agent's config, the shared encoder's config and
// weights (so a run is scored without the encoder's run folder), and the agent network.

#include <filesystem>
#include <memory>
#include <string>

#include "agent/actor_critic/actor_critic_net.h"
#include "agent/neonav/neonav_model.h"

namespace mjnav::agent {

struct BaselineRun {
  BaselineConfig config;
  ModelConfig encoder_config;
  std::string modality;
  Encoder encoder{nullptr};  ///< empty for TD-Semantic, which takes the images
  std::shared_ptr<ActorCriticNet> net;
};

/// The weights a run is scored with: best.pt (the highest training success rate), or
/// checkpoint.pt while training has kept none; fails naming `run_dir` when it has neither.
std::filesystem::path BaselinePolicyFile(const std::filesystem::path& run_dir);

/// The modules `file` describes with its weights, in eval mode on `device`; fails naming the
/// file when it is not a baseline checkpoint or its weights do not fit.
BaselineRun LoadBaselineCheckpoint(const std::filesystem::path& file, torch::Device device = torch::kCPU);

/// Loads `file`'s encoder and network weights into modules built with its configs.
void LoadBaselineWeights(const std::filesystem::path& file, Encoder& encoder, ActorCriticNet& net);

}  // namespace mjnav::agent
