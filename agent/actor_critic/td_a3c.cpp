// TD-A3C (Zhu et al. 2017, the paper's variant; DESIGN.md section 8): the current observation
// stacked with the previous three and the target through one shared (siamese) FC embedding, a
// fusion layer, then a scene-specific FC with policy and value heads. The training scenes have
// a head each; one more, shared head is trained on episodes of every scene (each training
// episode goes through the shared head with probability 1/2) and acts in scenes never seen.

#include "agent/actor_critic/actor_critic_net.h"
#include "agent/actor_critic/actor_critic_train.h"

namespace mjnav::agent {
namespace {

namespace nn = torch::nn;

class TdA3c : public ActorCriticNet {
 public:
  explicit TdA3c(const BaselineConfig& c)
      : ActorCriticNet(c), obs_(int64_t(c.views) * c.feature) {
    embed_ = register_module("embed", nn::Linear(c.history * obs_, c.embed));
    fusion_ = register_module("fusion", nn::Linear(2 * c.embed, c.fusion));
    const size_t heads = c.scenes.size() + 1;  // the training scenes', then the shared one
    for (size_t h = 0; h < heads; ++h) {
      scene_fc_.push_back(register_module("scene_fc" + std::to_string(h), nn::Linear(c.fusion, c.head)));
      policy_.push_back(register_module("policy" + std::to_string(h), nn::Linear(c.head, 7)));
      value_.push_back(register_module("value" + std::to_string(h), nn::Linear(c.head, 1)));
    }
  }

  // The past observations, oldest first, then a flag: 0 at an episode start.
  int64_t memory_size() const override { return (config_.history - 1) * obs_ + 1; }

  AgentOutput Step(const AgentStep& in, const torch::Tensor& memory) override {
    const int64_t b = in.views.size(0), past_width = (config_.history - 1) * obs_;
    torch::Tensor obs = in.views.reshape({b, obs_});
    torch::Tensor started = memory.narrow(1, past_width, 1) > 0.5;
    // At an episode start the current observation fills the stack (Zhu et al.'s frames).
    torch::Tensor past = torch::where(started, memory.narrow(1, 0, past_width), obs.repeat({1, config_.history - 1}));
    torch::Tensor stacked = torch::cat({past, obs}, 1);
    torch::Tensor e_obs = torch::relu(embed_(stacked));
    // The target repeated to the stack's width through the same FC: W (t, ..., t) is the sum of
    // W's column blocks times t, computed without the repeated copies.
    torch::Tensor w = embed_->weight.reshape({embed_->weight.size(0), int64_t(config_.history) * config_.views, config_.feature});
    torch::Tensor e_target = torch::relu(torch::nn::functional::linear(in.target, w.sum(1), embed_->bias));
    torch::Tensor fused = torch::relu(fusion_(torch::cat({e_obs, e_target}, 1)));
    AgentOutput out;
    out.logits = torch::zeros({b, 7}, fused.options());
    out.value = torch::zeros({b}, fused.options());
    torch::Tensor head = in.head.to(torch::kCPU);
    for (int64_t h = 0; h < int64_t(scene_fc_.size()); ++h) {
      torch::Tensor rows = (head == h).nonzero().squeeze(1);
      if (rows.numel() == 0) continue;
      rows = rows.to(fused.device());
      torch::Tensor z = torch::relu(scene_fc_[h](fused.index_select(0, rows)));
      out.logits = out.logits.index_copy(0, rows, policy_[h](z));
      out.value = out.value.index_copy(0, rows, value_[h](z).squeeze(1));
    }
    out.memory = torch::cat({stacked.narrow(1, obs_, past_width), torch::ones({b, 1}, fused.options())}, 1);
    return out;
  }

  bool scene_heads() const override { return true; }

 private:
  int64_t obs_;
  nn::Linear embed_{nullptr}, fusion_{nullptr};
  std::vector<nn::Linear> scene_fc_, policy_, value_;
};

}  // namespace

std::shared_ptr<ActorCriticNet> MakeTdA3c(const BaselineConfig& config) { return std::make_shared<TdA3c>(config); }

void TdA3cUnsupervisedSchedule(ActorCriticSchedule& s) {
  // TD-A3C-U: no supervision (no behaviour cloning, no ground-truth term), 1e6 updates.
  s.bc_updates = 0;
  s.updates = s.name == "paper" ? 1000000 : 2000;
  s.alpha_gt = 0;
}

}  // namespace mjnav::agent
