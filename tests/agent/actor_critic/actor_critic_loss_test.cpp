// The loss hooks of the actor-critic networks (agent/actor_critic/actor_critic_net.h): the
// default behaviour-cloning and advantage actor-critic losses by their formulas, TD-Semantic's
// action-value regression in their place, and which agents have scene heads.

#include <catch2/catch.hpp>

#include <string>

#include "agent/actor_critic/actor_critic_net.h"
#include "agent/actor_critic/actor_critic_train.h"
#include "agent/agent_registry.h"

namespace mjnav::agent {
namespace {

std::shared_ptr<ActorCriticNet> Net(const std::string& agent) {
  BaselineConfig c = BaselineConfig::Preset(agent, "cpu");
  c.views = 4;
  c.feature = c.TakesImages() ? 6 * 64 * 64 : 256;
  c.scenes = {"a", "b"};
  return MakeActorCriticNet(c);
}

/// Two steps of three environments with made-up values.
Rollout Made() {
  torch::manual_seed(3);
  Rollout r;
  r.returns = torch::randn({2, 3});
  r.value = torch::randn({2, 3});
  r.log_prob = -torch::rand({2, 3});
  r.entropy = torch::rand({2, 3});
  r.ground_truth = torch::tensor(1.25f);
  r.aux = torch::tensor(0.5f);
  return r;
}

TEST_CASE("the default loss is behaviour cloning's cross-entropy or advantage actor-critic's terms", "[torch]") {
  auto net = Net("td-a3c");
  const Rollout r = Made();
  const ActorCriticSchedule s = ActorCriticSchedule::For("td-a3c", "cpu");
  PolicyLoss bc = net->Loss(r, s, true);
  CHECK(std::string(bc.name) == "behaviour-cloning");
  CHECK(bc.loss.item<double>() == Approx(1.75));
  PolicyLoss ac = net->Loss(r, s, false);
  CHECK(std::string(ac.name) == "actor-critic");
  const torch::Tensor adv = r.returns - r.value;
  const double policy = -(r.log_prob * adv).mean().item<double>() - s.alpha_h * r.entropy.mean().item<double>();
  const double value = 0.5 * adv.pow(2).mean().item<double>();
  CHECK(ac.policy == Approx(policy));
  CHECK(ac.value == Approx(value));
  CHECK(ac.loss.item<double>() == Approx(policy + s.alpha_v * value + s.alpha_gt * 1.25 + 0.5));
  CHECK(net->uses_returns());
  CHECK(net->PolicyPhaseName(false) == nullptr);
}

TEST_CASE("TD-Semantic's loss regresses its action values in both phases and reads no returns", "[torch]") {
  auto net = Net("td-semantic");
  Rollout r = Made();
  r.action_values = {torch::ones({3, 7}), torch::zeros({3, 7})};
  r.reference_values = {torch::zeros({3, 7}), torch::full({3, 7}, 2.0)};
  const ActorCriticSchedule s = ActorCriticSchedule::For("td-semantic", "cpu");
  for (bool cloning : {true, false}) {
    PolicyLoss l = net->Loss(r, s, cloning);
    CHECK(std::string(l.name) == "value-regression");
    CHECK(l.loss.item<double>() == Approx((1.0 + 4.0) / 2));
    CHECK(l.value == Approx(2.5));
    CHECK(l.policy == 0);
  }
  CHECK_FALSE(net->uses_returns());
  CHECK(std::string(net->PolicyPhaseName(true)) == "value regression (expert's actions)");
  CHECK(std::string(net->PolicyPhaseName(false)) == "value regression (own actions)");
}

TEST_CASE("only TD-A3C's networks have scene heads", "[torch]") {
  for (const std::string& agent : AgentNames(true)) {
    INFO(agent);
    CHECK(Net(agent)->scene_heads() == (agent == "td-a3c" || agent == "td-a3c-u"));
  }
}

}  // namespace
}  // namespace mjnav::agent
