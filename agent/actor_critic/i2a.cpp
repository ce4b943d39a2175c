// I2A (Racaniere, Weber et al. 2017; the paper re-implements it on first-person views; DESIGN.md
// section 8). An environment model, trained first on the dataset's transitions and then
// frozen, predicts the next observation's features and the reward from the observation, the
// target and an action. Each of the 7 actions starts one imagined rollout of `rollout_depth`
// steps (after the first, the rollout policy acts); a GRU reads each rollout backwards; the
// rollout codes and a model-free path over the observation and target feed an FC, then the
// policy and value heads. The rollout policy is distilled from the agent's policy alongside.

#include "agent/actor_critic/actor_critic_net.h"
#include "agent/actor_critic/actor_critic_train.h"

namespace mjnav::agent {
namespace {

namespace nn = torch::nn;

class I2a : public ActorCriticNet {
 public:
  explicit I2a(const BaselineConfig& c) : ActorCriticNet(c), obs_(int64_t(c.views) * c.feature) {
    model_ = register_module("model", nn::Sequential(nn::Linear(obs_ + c.feature + 7, c.model_hidden), nn::ReLU(),
                                                     nn::Linear(c.model_hidden, c.model_hidden), nn::ReLU()));
    model_obs_ = register_module("model_obs", nn::Linear(c.model_hidden, obs_));
    model_reward_ = register_module("model_reward", nn::Linear(c.model_hidden, 1));
    rollout_policy_ = register_module("rollout_policy",
                                      nn::Sequential(nn::Linear(obs_ + c.feature, c.head), nn::ReLU(), nn::Linear(c.head, 7)));
    step_embed_ = register_module("step_embed", nn::Linear(obs_ + 1, c.rollout_hidden));
    encoder_ = register_module("rollout_encoder", nn::GRUCell(c.rollout_hidden, c.rollout_hidden));
    model_free_ = register_module("model_free", nn::Linear(obs_ + c.feature, c.embed));
    aggregate_ = register_module("aggregate", nn::Linear(7 * c.rollout_hidden + c.embed, c.head));
    policy_ = register_module("policy", nn::Linear(c.head, 7));
    value_ = register_module("value", nn::Linear(c.head, 1));
  }

  int64_t memory_size() const override { return 0; }

  std::vector<torch::Tensor> environment_model_parameters() override {
    std::vector<torch::Tensor> p = model_->parameters();
    for (auto* m : {&model_obs_, &model_reward_})
      for (auto& t : (*m)->parameters()) p.push_back(t);
    return p;
  }

  std::vector<torch::Tensor> policy_parameters() override {
    std::vector<torch::Tensor> p;
    for (auto& t : rollout_policy_->parameters()) p.push_back(t);
    for (auto* m : {&step_embed_, &model_free_, &aggregate_, &policy_, &value_})
      for (auto& t : (*m)->parameters()) p.push_back(t);
    for (auto& t : encoder_->parameters()) p.push_back(t);
    return p;
  }

  torch::Tensor EnvironmentModelLoss(const torch::Tensor& views, const torch::Tensor& target, const torch::Tensor& action,
                                     const torch::Tensor& next_views, const torch::Tensor& reward) override {
    const int64_t n = views.size(0);
    auto [next, r] = Imagine(views.reshape({n, obs_}), target, action);
    return torch::mse_loss(next, next_views.reshape({n, obs_})) + torch::mse_loss(r, reward);
  }

  AgentOutput Step(const AgentStep& in, const torch::Tensor& memory) override {
    const int64_t b = in.views.size(0), h = config_.rollout_hidden;
    torch::Tensor obs = in.views.reshape({b, obs_});
    // The imagined rollouts: no gradient reaches the frozen environment model or, through the
    // chosen actions, the rollout policy.
    std::vector<torch::Tensor> imagined_obs, imagined_reward;
    {
      torch::NoGradGuard no_grad;
      torch::Tensor o = obs.repeat({7, 1});  // rows a * b + i: rollout of action a from episode i
      torch::Tensor g = in.target.repeat({7, 1});
      torch::Tensor a = torch::eye(7, obs.options()).repeat_interleave(b, 0);
      for (int d = 0; d < config_.rollout_depth; ++d) {
        auto [next, r] = Imagine(o, g, a);
        imagined_obs.push_back(next);
        imagined_reward.push_back(r.unsqueeze(1));
        o = next;
        if (d + 1 < config_.rollout_depth)  // the rollout policy picks the next imagined action
          a = torch::one_hot(rollout_policy_->forward(torch::cat({o, g}, 1)).argmax(1), 7).to(obs.dtype());
      }
    }
    torch::Tensor code = torch::zeros({7 * b, h}, obs.options());
    for (int d = config_.rollout_depth - 1; d >= 0; --d)  // read backwards, the last step first
      code = encoder_(torch::relu(step_embed_(torch::cat({imagined_obs[d], imagined_reward[d]}, 1))), code);
    torch::Tensor codes = code.reshape({7, b, h}).permute({1, 0, 2}).reshape({b, 7 * h});
    torch::Tensor observed = torch::cat({obs, in.target}, 1);
    torch::Tensor free = torch::relu(model_free_(observed));
    torch::Tensor z = torch::relu(aggregate_(torch::cat({codes, free}, 1)));
    AgentOutput out;
    out.logits = policy_(z);
    out.value = value_(z).squeeze(1);
    out.memory = memory;
    // Distillation: the rollout policy learns the agent's policy (not the other way round).
    torch::Tensor teacher = torch::softmax(out.logits.detach(), 1);
    out.aux_loss = -config_.distill_weight * (teacher * torch::log_softmax(rollout_policy_->forward(observed), 1)).sum(1);
    return out;
  }

 private:
  /// The environment model: the next observation (as a change of the current) and the reward.
  std::pair<torch::Tensor, torch::Tensor> Imagine(const torch::Tensor& obs, const torch::Tensor& target,
                                                  const torch::Tensor& action) {
    torch::Tensor hidden = model_->forward(torch::cat({obs, target, action}, 1));
    return {obs + model_obs_(hidden), model_reward_(hidden).squeeze(1)};
  }

  int64_t obs_;
  nn::Sequential model_{nullptr};
  nn::Linear model_obs_{nullptr}, model_reward_{nullptr};
  nn::Sequential rollout_policy_{nullptr};
  nn::Linear step_embed_{nullptr};
  nn::GRUCell encoder_{nullptr};
  nn::Linear model_free_{nullptr}, aggregate_{nullptr}, policy_{nullptr}, value_{nullptr};
};

}  // namespace

std::shared_ptr<ActorCriticNet> MakeI2a(const BaselineConfig& config) { return std::make_shared<I2a>(config); }

void I2aSchedule(ActorCriticSchedule& s) {
  // The environment model first: as many updates as behaviour cloning in the paper's recipe.
  s.model_updates = s.name == "paper" ? 50000 : 400;
}

}  // namespace mjnav::agent
