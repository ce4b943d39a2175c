#pragma once
// A trained NeoNav run read back from its checkpoint.pt: the config, the input modality and the
// modules (encoder, heads and, when trained with one, the goal checker), ready to act.

#include <filesystem>

#include "agent/common/encoder.h"
#include "agent/neonav/goal_checker.h"
#include "agent/neonav/neonav_model.h"

namespace mjnav::agent {

/// Loads the weights into modules built with the checkpoint's config; `checker` too when given
/// (a run trained with a goal checker).
void LoadWeights(const std::filesystem::path& file, Encoder& encoder, NeoNavHeads& heads,
                 GoalChecker* checker = nullptr);

/// The goal checker of a config that has one, built to fit the encoder's features and K.
GoalChecker MakeGoalChecker(const ModelConfig& config);

/// A trained run ready to act: its config, input modality and modules (eval mode, on `device`).
struct LoadedRun {
  ModelConfig config;
  std::string modality;
  Encoder encoder{nullptr};
  NeoNavHeads heads{nullptr};
  GoalChecker checker{nullptr};  ///< when config.goal_checker > 0
  double checker_threshold = 0.5;
};
/// Fails naming `run_dir` when it holds no checkpoint.pt.
LoadedRun LoadRun(const std::filesystem::path& run_dir, torch::Device device = torch::kCPU);

}  // namespace mjnav::agent
