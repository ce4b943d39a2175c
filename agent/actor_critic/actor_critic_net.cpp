#include "agent/actor_critic/actor_critic_net.h"

#include "agent/agent_registry.h"
#include "core/error.h"

namespace mjnav::agent {

torch::Tensor ActorCriticNet::EnvironmentModelLoss(const torch::Tensor&, const torch::Tensor&, const torch::Tensor&,
                                                   const torch::Tensor&, const torch::Tensor&) {
  MJNAV_FAIL(config_.AgentName() << " has no environment model");
}

std::shared_ptr<ActorCriticNet> MakeActorCriticNet(const BaselineConfig& config) {
  config.Validate();
  const AgentEntry* row = FindAgent(config.agent);
  MJNAV_CHECK(row && row->actor_critic, "agent: unknown actor-critic agent '" << config.agent << "'");
  return row->make_net(config);
}

}  // namespace mjnav::agent
