#pragma once
// The configuration of the paper's learned baselines (DESIGN.md section 8): which agent, its
// widths from a preset, the input it takes (K views of `feature` values each, from the shared
// frozen encoder; TD-Semantic's are the images themselves, in_channels x side x side) and the
// training scenes of TD-A3C's scene-specific heads. Plain struct, JSON round trip, first
// differing field named (for checkpoints). No torch here.

#include <string>
#include <vector>

#include "core/json_io.h"

namespace mjnav::agent {

struct BaselineConfig {
  std::string agent = "td-a3c";  ///< an actor-critic agent of the registry (agent/agent_registry.h)
  std::string preset = "cpu";    ///< what the widths came from: cpu or paper
  int views = 4;                 ///< K views per observation (1: the front view only)
  int feature = 256;             ///< one view's feature width: the shared encoder's
  int in_channels = 2;           ///< of the images: depth 2, RGB 3, RGB-D 5, TD-Semantic's masks 6
  int history = 4;               ///< TD-A3C: observations stacked, the current and the previous three
  int embed = 128;               ///< TD-A3C siamese FC, Gated-LSTM feature FC, I2A model-free FC, TD-Semantic tower and goal FC
  int fusion = 128;              ///< TD-A3C fusion layer, TD-Semantic's two FC layers
  int head = 128;                ///< TD-A3C scene FC; Gated-LSTM and I2A policy/value hidden layer
  int lstm = 128;                ///< Gated-LSTM's and TD-Semantic's LSTM
  int rollout_depth = 3;         ///< I2A: imagined steps per action
  int rollout_hidden = 64;       ///< I2A: the rollout encoder's GRU
  int model_hidden = 256;        ///< I2A: the environment model's hidden layer
  double distill_weight = 0.01;  ///< I2A: the rollout policy's distillation loss
  std::vector<std::string> scenes;  ///< TD-A3C: the training scenes with their own heads

  /// The widths of `agent` at `preset` ("paper": the published ones; "cpu": narrower, the same
  /// shapes), with the agent's own where its registry row has them. Throws for an unknown agent
  /// or preset.
  static BaselineConfig Preset(const std::string& agent, const std::string& preset);
  void Validate() const;
  Json ToJson() const;
  static BaselineConfig FromJson(const JsonField& f);
  /// The agent's name in tables, e.g. "TD-A3C (cpu)", "I2A (RGB, paper)", "Gated-LSTM-A3C (K=1,
  /// cpu)": its registry row's display name, then the input and the preset.
  std::string AgentName() const;
  /// Its registry row says so (TD-Semantic): label goals (a one-hot category) and its own
  /// convolutions on the images, no shared encoder; it regresses action values instead of
  /// learning a policy and a value.
  bool TakesImages() const;
  /// "" when equal, else "FIELD: A here, B there" for the first field that differs.
  std::string FirstDifference(const BaselineConfig& other) const;
};

}  // namespace mjnav::agent
