// TD-Semantic (Mousavian et al. 2019, `cognitive_planning`; DESIGN.md section 8): each view's
// image (per-category masks from the segmentation, or depth / RGB / RGB-D) through convolutions
// (kernels 8/4/3, strides 4/2/1, 8/16/16 channels, shared by the K views) and an FC; the one-hot
// category goal through an FC; two FC layers, an LSTM that also takes the previous action, and
// 7 action values. It regresses the reference's action values (TrainingEnvs::ActionValues) and
// acts on the highest: its logits are the values sharpened by kValueTemperature.

#include <cmath>

#include "agent/actor_critic/actor_critic_net.h"
#include "benchmark/task_sampler.h"
#include "core/error.h"

namespace mjnav::agent {
namespace {

namespace nn = torch::nn;

/// Values 0.5 apart (one action closer) become probabilities about e^5 apart.
constexpr double kValueTemperature = 0.1;

class TdSemantic : public ActorCriticNet {
 public:
  explicit TdSemantic(const BaselineConfig& c) : ActorCriticNet(c) {
    side_ = int64_t(std::lround(std::sqrt(double(c.feature) / c.in_channels)));
    MJNAV_CHECK(side_ * side_ * c.in_channels == c.feature,
                "TD-Semantic: feature " << c.feature << " is not " << c.in_channels << " square images");
    MJNAV_CHECK(side_ >= 36, "TD-Semantic: images of " << side_ << " pixels; its convolutions need at least 36 a side");
    tower_ = register_module(
        "tower", nn::Sequential(nn::Conv2d(nn::Conv2dOptions(c.in_channels, 8, 8).stride(4)), nn::ReLU(),
                                nn::Conv2d(nn::Conv2dOptions(8, 16, 4).stride(2)), nn::ReLU(),
                                nn::Conv2d(nn::Conv2dOptions(16, 16, 3).stride(1)), nn::ReLU(), nn::Flatten()));
    const int64_t flat = tower_->forward(torch::zeros({1, c.in_channels, side_, side_})).size(1);
    tower_fc_ = register_module("tower_fc", nn::Linear(flat, c.embed));
    goal_fc_ = register_module("goal_fc", nn::Linear(int64_t(benchmark::SemanticCategories().size()), c.embed));
    fc1_ = register_module("fc1", nn::Linear(int64_t(c.views + 1) * c.embed, c.fusion));
    fc2_ = register_module("fc2", nn::Linear(c.fusion, c.fusion));
    lstm_ = register_module("lstm", nn::LSTMCell(c.fusion + 7, c.lstm));
    values_ = register_module("values", nn::Linear(c.lstm, 7));
  }

  torch::Tensor EmbedViews(const torch::Tensor& views) override {
    return torch::relu(tower_fc_(tower_->forward(views.reshape({-1, config_.in_channels, side_, side_}))));
  }

  // The LSTM's h and c.
  int64_t memory_size() const override { return 2 * int64_t(config_.lstm); }

  AgentOutput Step(const AgentStep& in, const torch::Tensor& memory) override {
    const int64_t b = in.views.size(0), h = config_.lstm;
    MJNAV_CHECK(in.target.dim() == 2 && in.target.size(1) == int64_t(benchmark::SemanticCategories().size()),
                "TD-Semantic: the goal must be a one-hot category, got " << in.target.sizes());
    torch::Tensor seen = (in.embedded ? in.views : EmbedViews(in.views.reshape({b * config_.views, -1}))).reshape({b, -1});
    torch::Tensor goal = torch::relu(goal_fc_(in.target));
    torch::Tensor x = torch::relu(fc2_(torch::relu(fc1_(torch::cat({seen, goal}, 1)))));
    auto [hidden, cell] = lstm_(torch::cat({x, in.prev}, 1), std::make_tuple(memory.narrow(1, 0, h), memory.narrow(1, h, h)));
    AgentOutput out;
    out.action_values = values_(hidden);
    out.logits = out.action_values / kValueTemperature;
    out.value = std::get<0>(out.action_values.max(1));
    out.memory = torch::cat({hidden, cell}, 1);
    return out;
  }

  // The action values' squared error against the reference's, in both phases (on the expert's
  // episodes, then on its own); the returns are not used.
  PolicyLoss Loss(const Rollout& r, const ActorCriticSchedule&, bool) override {
    std::vector<torch::Tensor> errors;
    for (size_t t = 0; t < r.action_values.size(); ++t)
      errors.push_back((r.action_values[t] - r.reference_values[t]).pow(2).mean(1));
    PolicyLoss out;
    out.loss = torch::stack(errors).mean();
    out.value = out.loss.item<double>();
    out.name = "value-regression";
    return out;
  }
  bool uses_returns() const override { return false; }
  const char* PolicyPhaseName(bool cloning) const override {
    return cloning ? "value regression (expert's actions)" : "value regression (own actions)";
  }

 private:
  int64_t side_ = 0;
  nn::Sequential tower_{nullptr};
  nn::Linear tower_fc_{nullptr}, goal_fc_{nullptr}, fc1_{nullptr}, fc2_{nullptr}, values_{nullptr};
  nn::LSTMCell lstm_{nullptr};
};

}  // namespace

std::shared_ptr<ActorCriticNet> MakeTdSemantic(const BaselineConfig& config) { return std::make_shared<TdSemantic>(config); }

void TdSemanticWidths(BaselineConfig& c) {
  // Mousavian et al.: each input's convolutions and the goal to FC 128, then 2 x FC 2048 and an
  // LSTM 2048 (cpu: 256 each).
  c.in_channels = 6;
  c.embed = 128;
  c.fusion = c.lstm = c.preset == "paper" ? 2048 : 256;
}

}  // namespace mjnav::agent
