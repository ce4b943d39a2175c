#include "agent/actor_critic/actor_critic_net.h"

#include "core/error.h"

namespace mjnav::agent {

torch::Tensor ActorCriticNet::EnvironmentModelLoss(const torch::Tensor&, const torch::Tensor&, const torch::Tensor&,
                                                   const torch::Tensor&, const torch::Tensor&) {
  MJNAV_FAIL(config_.AgentName() << " has no environment model");
}

std::shared_ptr<ActorCriticNet> MakeActorCriticNet(const BaselineConfig& config) {
  config.Validate();
  if (config.agent == "td-a3c" || config.agent == "td-a3c-u") return MakeTdA3c(config);
  if (config.agent == "gated-lstm-a3c") return MakeGatedLstmA3c(config);
  if (config.agent == "i2a") return MakeI2a(config);
  if (config.agent == "td-semantic") return MakeTdSemantic(config);
  MJNAV_FAIL("agent: unknown actor-critic agent '" << config.agent << "'");
}

}  // namespace mjnav::agent
