#pragma once
// The networks of the actor-critic baselines behind one interface (torch): one step of B
// episodes from their K view features, the target view's feature, the previous action and a
// per-episode memory (TD-A3C's stacked past observations, Gated-LSTM's LSTM state; zeros at an
// episode start), to action logits and a value. One file per agent: td_a3c.cpp,
// gated_lstm_a3c.cpp, i2a.cpp, td_semantic.cpp (its views are the images themselves and its
// target a one-hot category).
//
// The loss of a policy update is the network's too: the default is behaviour cloning's
// cross-entropy and advantage actor-critic's (policy, value, entropy, ground-truth terms); an
// agent overrides Loss (TD-Semantic regresses its action values). What an agent's inputs are
// (the images as features, a label goal) is its registry row's (agent/agent_registry.h).

#include <memory>
#include <vector>

#include <torch/torch.h>

#include "agent/actor_critic/actor_critic_train.h"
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
  torch::Tensor action_values;  ///< [B, 7] regressed action values (TD-Semantic), or undefined
};

/// What one policy update unrolled: T steps of B environments.
struct Rollout {
  torch::Tensor returns;   ///< [T, B] discounted returns, bootstrapped from the value after the
                           ///< last step where the loss uses them (uses_returns) and not cloning
  torch::Tensor value;     ///< [T, B]
  torch::Tensor log_prob;  ///< [T, B] of the actions taken (the expert's when cloning)
  torch::Tensor entropy;   ///< [T, B] of the policy
  torch::Tensor ground_truth;  ///< [] mean multi-hot cross-entropy against the optimal actions
  torch::Tensor aux;           ///< [] mean of the steps' aux_loss, zero when the net has none
  /// Per step, where the net outputs action_values: those [B, 7] and the reference's [B, 7]
  /// (TrainingEnvs::ActionValues).
  std::vector<torch::Tensor> action_values, reference_values;
};

struct PolicyLoss {
  torch::Tensor loss;
  double policy = 0, value = 0;  ///< the terms the log reports (0 where a loss has none)
  const char* name = "";         ///< in messages: "actor-critic", "behaviour-cloning", ...
};

class ActorCriticNet : public torch::nn::Module {
 public:
  explicit ActorCriticNet(BaselineConfig config) : config_(std::move(config)) {}
  const BaselineConfig& config() const { return config_; }
  /// Width M of the per-episode memory (0 for a reactive agent).
  virtual int64_t memory_size() const = 0;
  virtual AgentOutput Step(const AgentStep& in, const torch::Tensor& memory) = 0;
  /// The loss of one policy update: behaviour cloning (`cloning`: the cross-entropy and the
  /// aux loss) or advantage actor-critic with the schedule's weights.
  virtual PolicyLoss Loss(const Rollout& r, const ActorCriticSchedule& s, bool cloning);
  /// Whether Loss reads Rollout.returns after cloning (false: the bootstrap value is not computed).
  virtual bool uses_returns() const { return true; }
  /// The names of the behaviour-cloning and actor-critic phases in progress and logs, where an
  /// agent's loss makes them something else (nullptr: those).
  virtual const char* PolicyPhaseName(bool /*cloning*/) const { return nullptr; }
  /// TD-A3C: a policy head per training scene and a shared one (AgentStep.head); each training
  /// episode takes the shared head or its scene's at even odds.
  virtual bool scene_heads() const { return false; }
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
