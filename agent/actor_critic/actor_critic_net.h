#pragma once
// The networks of the actor-critic baselines behind one interface (torch): one step of B
// episodes from their K view features, the target view's feature, the previous action and a
// per-episode memory (TD-A3C's stacked past observations, Gated-LSTM's LSTM state; zeros at an
// episode start), to action logits and a value. One file per agent: td_a3c.cpp,
// gated_lstm_a3c.cpp, i2a.cpp, td_semantic.cpp (its views are the images themselves and its
// target a one-hot category).

#include <memory>
#include <vector>

#include <torch/torch.h>

#include "agent/actor_critic/baseline_config.h"

namespace mjnav::agent {

struct AgentStep {
  torch::Tensor views;   ///< [B, K, F] features of the K views at the node, view 0 the heading
  torch::Tensor target;  ///< [B, F] the target view's feature; TD-Semantic: [B, 5] one-hot category
  torch::Tensor prev;    ///< [B, 7] one-hot previous action, zeros at an episode start
  torch::Tensor head;    ///< [B] long, CPU: TD-A3C's scene head; config.scenes.size() = the shared head
  bool embedded = false; ///< views are [B, K, E], already through EmbedViews
};

struct AgentOutput {
  torch::Tensor logits;    ///< [B, 7]
  torch::Tensor value;     ///< [B]
  torch::Tensor memory;    ///< [B, M] the memory after this step
  torch::Tensor aux_loss;  ///< [B] an agent's own extra loss (I2A's distillation), or undefined
  torch::Tensor action_values;  ///< [B, 7] TD-Semantic's regressed action values, or undefined
};

class ActorCriticNet : public torch::nn::Module {
 public:
  explicit ActorCriticNet(BaselineConfig config) : config_(std::move(config)) {}
  const BaselineConfig& config() const { return config_; }
  /// Width M of the per-episode memory (0 for a reactive agent).
  virtual int64_t memory_size() const = 0;
  virtual AgentOutput Step(const AgentStep& in, const torch::Tensor& memory) = 0;
  /// TD-Semantic: each view's embedding [N, E] from its image [N, F] (the convolutions and their
  /// FC), so a policy with fixed weights computes it once per state (AgentStep.embedded); the
  /// others' features are their embedding.
  virtual torch::Tensor EmbedViews(const torch::Tensor& views) { return views; }
  /// The parameters the policy losses train (I2A's environment model is trained before and
  /// stays frozen).
  virtual std::vector<torch::Tensor> policy_parameters() { return parameters(); }
  /// I2A: the environment model's parameters and its loss on true transitions (views and
  /// target [N, K, F], [N, F], action one-hot [N, 7], the next views [N, K, F] and reward [N]);
  /// the others have none.
  virtual std::vector<torch::Tensor> environment_model_parameters() { return {}; }
  virtual torch::Tensor EnvironmentModelLoss(const torch::Tensor& views, const torch::Tensor& target,
                                             const torch::Tensor& action, const torch::Tensor& next_views,
                                             const torch::Tensor& reward);

 protected:
  BaselineConfig config_;
};

/// The network of `config.agent`, by its registry row (TD-A3C-U has TD-A3C's).
std::shared_ptr<ActorCriticNet> MakeActorCriticNet(const BaselineConfig& config);

}  // namespace mjnav::agent
