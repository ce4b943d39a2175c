// Gated-LSTM-A3C (House3D's gated-attention policy, Wu et al. 2018, with an image goal as the
// paper has it; DESIGN.md section 8): the observation's features through an FC, gated
// multiplicatively by sigmoid(FC(goal)), an LSTM over the gated features and the previous
// action, and policy and value MLPs on the LSTM output with the gated features. Trained with
// BPTT over the unrolled steps.

#include "agent/actor_critic/actor_critic_net.h"

namespace mjnav::agent {
namespace {

namespace nn = torch::nn;

class GatedLstmA3c : public ActorCriticNet {
 public:
  explicit GatedLstmA3c(const BaselineConfig& c) : ActorCriticNet(c) {
    features_ = register_module("features", nn::Linear(int64_t(c.views) * c.feature, c.embed));
    gate_ = register_module("gate", nn::Linear(c.feature, c.embed));
    lstm_ = register_module("lstm", nn::LSTMCell(c.embed + 7, c.lstm));
    policy_ = register_module("policy", nn::Sequential(nn::Linear(c.lstm + c.embed, c.head), nn::ReLU(), nn::Linear(c.head, 7)));
    value_ = register_module("value", nn::Sequential(nn::Linear(c.lstm + c.embed, c.head), nn::ReLU(), nn::Linear(c.head, 1)));
  }

  // The LSTM's h and c.
  int64_t memory_size() const override { return 2 * int64_t(config_.lstm); }

  AgentOutput Step(const AgentStep& in, const torch::Tensor& memory) override {
    const int64_t b = in.views.size(0), h = config_.lstm;
    torch::Tensor x = torch::relu(features_(in.views.reshape({b, -1})));
    torch::Tensor gated = x * torch::sigmoid(gate_(in.target));
    auto [hidden, cell] = lstm_(torch::cat({gated, in.prev}, 1),
                                std::make_tuple(memory.narrow(1, 0, h), memory.narrow(1, h, h)));
    torch::Tensor z = torch::cat({hidden, gated}, 1);
    AgentOutput out;
    out.logits = policy_->forward(z);
    out.value = value_->forward(z).squeeze(1);
    out.memory = torch::cat({hidden, cell}, 1);
    return out;
  }

 private:
  nn::Linear features_{nullptr}, gate_{nullptr};
  nn::LSTMCell lstm_{nullptr};
  nn::Sequential policy_{nullptr}, value_{nullptr};
};

}  // namespace

std::shared_ptr<ActorCriticNet> MakeGatedLstmA3c(const BaselineConfig& config) {
  return std::make_shared<GatedLstmA3c>(config);
}

void GatedLstmA3cWidths(BaselineConfig& c) {
  // House3D: features and LSTM 256.
  if (c.preset == "paper") c.embed = c.head = 256;
}

}  // namespace mjnav::agent
