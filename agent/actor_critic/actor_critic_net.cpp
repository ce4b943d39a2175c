#include "agent/actor_critic/actor_critic_net.h"

#include "agent/agent_registry.h"
#include "core/error.h"

namespace mjnav::agent {

torch::Tensor ActorCriticNet::EnvironmentModelLoss(const torch::Tensor&, const torch::Tensor&, const torch::Tensor&,
                                                   const torch::Tensor&, const torch::Tensor&) {
  MJNAV_FAIL(config_.AgentName() << " has no environment model");
}

PolicyLoss ActorCriticNet::Loss(const Rollout& r, const ActorCriticSchedule& s, bool cloning) {
  PolicyLoss out;
  if (cloning) {
    out.loss = r.ground_truth + r.aux;
    out.name = "behaviour-cloning";
    return out;
  }
  torch::Tensor policy = -(r.log_prob * (r.returns - r.value).detach()).mean() - s.alpha_h * r.entropy.mean();
  torch::Tensor value_loss = 0.5 * (r.returns - r.value).pow(2).mean();
  out.loss = policy + s.alpha_v * value_loss + s.alpha_gt * r.ground_truth + r.aux;
  out.policy = policy.item<double>();
  out.value = value_loss.item<double>();
  out.name = "actor-critic";
  return out;
}

std::shared_ptr<ActorCriticNet> MakeActorCriticNet(const BaselineConfig& config) {
  config.Validate();
  const AgentEntry* row = FindAgent(config.agent);
  MJNAV_CHECK(row && row->actor_critic, "agent: unknown actor-critic agent '" << config.agent << "'");
  return row->make_net(config);
}

}  // namespace mjnav::agent
