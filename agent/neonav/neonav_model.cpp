#include "agent/neonav/neonav_model.h"

#include "core/nav_graph.h"

namespace mjnav::agent {

namespace nn = torch::nn;

namespace {

nn::Sequential Mlp(int in, const std::vector<int>& widths) {
  nn::Sequential s;
  for (int w : widths) {
    s->push_back(nn::Linear(in, w));
    s->push_back(nn::ReLU());
    in = w;
  }
  return s;
}

torch::Tensor OneHotOrZeros(torch::Tensor t, int64_t rows) {
  return t.defined() ? t : torch::zeros({rows, 7});
}

}  // namespace

NeoNavHeadsImpl::NeoNavHeadsImpl(const ModelConfig& config) : config_(config) {
  config_.Validate();
  const ModelConfig& c = config_;
  if (c.goal == "label") goal_embed_ = register_module("goal_embed", nn::Linear(c.labels, c.feature));
  q_view_ = register_module("q_view", nn::Linear(c.feature, c.view_fc));
  q_body_ = register_module("q_body", Mlp((c.views + 1) * c.view_fc, c.q_layers));
  q_mu_ = register_module("q_mu", nn::Linear(c.q_layers.back(), c.latent));
  q_logvar_ = register_module("q_logvar", nn::Linear(c.q_layers.back(), c.latent));
  if (c.prior == "mop") {
    p_front_ = register_module("p_front", nn::Linear(c.feature, c.prior_fc));
    p_action_ = register_module("p_action", nn::Linear(7, c.prior_fc));
    p_body_ = register_module("p_body", nn::Linear(2 * c.prior_fc, c.prior_fc));
    p_mu_ = register_module("p_mu", nn::Linear(c.prior_fc, c.latent));
    p_logvar_ = register_module("p_logvar", nn::Linear(c.prior_fc, c.latent));
  }
  generator_ = register_module("generator", nn::Sequential(
      nn::Linear(c.latent, c.gen_hidden), nn::ReLU(), nn::Linear(c.gen_hidden, c.feature), nn::ReLU()));
  if (c.pixel_decoder) {
    // 5 transposed convolutions: 1 -> 4 -> 8 -> 16 -> 32 -> 64 pixels.
    nn::Sequential d;
    int in = c.latent;
    const int widths[5] = {256, 128, 64, 32, c.in_channels};
    for (int k = 0; k < 5; ++k) {
      auto opt = k == 0 ? nn::ConvTranspose2dOptions(in, widths[k], 4)
                        : nn::ConvTranspose2dOptions(in, widths[k], 4).stride(2).padding(1);
      d->push_back(nn::ConvTranspose2d(opt));
      if (k < 4) d->push_back(nn::ReLU());
      in = widths[k];
    }
    decoder_ = register_module("decoder", d);
  }
  c_action_ = register_module("c_action", nn::Linear(7, c.action_fc));
  auto layers = c.classifier_layers;
  classifier_ = register_module("classifier", Mlp(2 * c.feature + c.action_fc, layers));
  classifier_->push_back(nn::Linear(layers.back(), 7));
}

torch::Tensor NeoNavHeadsImpl::Classify(torch::Tensor front, torch::Tensor neo, torch::Tensor prev) {
  torch::Tensor a = torch::relu(c_action_->forward(OneHotOrZeros(prev, front.size(0))));
  return classifier_->forward(torch::cat({front, neo, a}, 1));
}

NeoNavHeadsImpl::Output NeoNavHeadsImpl::forward(torch::Tensor views, torch::Tensor target,
                                                 torch::Tensor prev_action, torch::Tensor action,
                                                 bool sample, torch::Tensor noise) {
  const int64_t b = views.size(0);
  Output out;
  // A label goal takes the target view's place as a learned feature.
  torch::Tensor goal = goal_embed_ ? torch::relu(goal_embed_->forward(target)) : target;
  torch::Tensor all = torch::cat({views, goal.unsqueeze(1)}, 1);         // [B, K+1, F]
  torch::Tensor h = torch::relu(q_view_->forward(all)).reshape({b, -1});  // [B, (K+1) view_fc]
  h = q_body_->forward(h);
  out.mu_q = q_mu_->forward(h);
  out.logvar_q = q_logvar_->forward(h);
  torch::Tensor z = out.mu_q;
  if (config_.generate && sample)
    z = out.mu_q + (noise.defined() ? noise : torch::randn_like(out.mu_q)) * torch::exp(0.5 * out.logvar_q);
  torch::Tensor front = views.select(1, 0);
  if (config_.prior == "mop") {
    torch::Tensor f = torch::relu(p_front_->forward(front));
    torch::Tensor a = torch::relu(p_action_->forward(OneHotOrZeros(action, b)));
    torch::Tensor p = torch::relu(p_body_->forward(torch::cat({f, a}, 1)));
    out.mu_p = p_mu_->forward(p);
    out.logvar_p = p_logvar_->forward(p);
  } else {
    out.mu_p = torch::zeros_like(out.mu_q);
    out.logvar_p = torch::zeros_like(out.logvar_q);
  }
  out.neo_feature = generator_->forward(z);
  if (decoder_) out.image = decoder_->forward(z.reshape({b, config_.latent, 1, 1}));
  out.logits = Classify(front, out.neo_feature, prev_action);
  return out;
}

torch::Tensor NeoNavHeadsImpl::ClassifyWithNext(torch::Tensor front, torch::Tensor next,
                                                torch::Tensor prev_action) {
  return Classify(front, next, prev_action);
}

torch::Tensor NeoNavHeadsImpl::Act(torch::Tensor views, torch::Tensor target, torch::Tensor prev_action) {
  return torch::softmax(forward(views, target, prev_action, {}, false).logits, 1);
}

torch::Tensor GaussianKl(torch::Tensor mu_q, torch::Tensor logvar_q, torch::Tensor mu_p,
                         torch::Tensor logvar_p) {
  torch::Tensor ratio = torch::exp(logvar_q - logvar_p);
  torch::Tensor mahalanobis = (mu_q - mu_p).pow(2) * torch::exp(-logvar_p);
  return 0.5 * (logvar_p - logvar_q + ratio + mahalanobis - 1).sum(1);
}

torch::Tensor MultiHotCrossEntropy(torch::Tensor logits, torch::Tensor optimal_mask) {
  torch::Tensor log_p = torch::log_softmax(logits, 1);
  torch::Tensor masked = log_p.masked_fill(optimal_mask <= 0, -std::numeric_limits<float>::infinity());
  return -torch::logsumexp(masked, 1);
}

torch::Tensor StopWeightedMean(torch::Tensor rows, torch::Tensor optimal_mask, double stop_weight) {
  if (stop_weight == 1.0) return rows.mean();
  torch::Tensor w = 1 + (stop_weight - 1) * optimal_mask.select(1, kStop);
  return (w * rows).sum() / w.sum();
}

torch::Tensor Scaled(torch::Tensor term, double share) { return share == 1.0 ? term : term * share; }

LossTerms NeoNavLoss(const ModelConfig& c, const NeoNavHeadsImpl::Output& out,
                     torch::Tensor next_feature, torch::Tensor optimal_mask, torch::Tensor next_image,
                     double stop_weight, const BatchShare& share) {
  LossTerms t;
  t.recon = Scaled((out.neo_feature - next_feature).pow(2).sum(1).mean(), share.rows);
  t.kl = c.generate ? Scaled(GaussianKl(out.mu_q, out.logvar_q, out.mu_p, out.logvar_p).mean(), share.rows)
                    : torch::zeros({}, out.logits.options());
  t.ce = Scaled(StopWeightedMean(MultiHotCrossEntropy(out.logits, optimal_mask), optimal_mask, stop_weight), share.stop);
  t.pixel = torch::zeros({}, out.logits.options());
  if (out.image.defined() && next_image.defined())
    t.pixel = Scaled((out.image - next_image).pow(2).sum({1, 2, 3}).mean(), share.rows);
  t.total = c.alpha * (t.recon + t.pixel) + c.beta * t.kl + c.gamma * t.ce;
  return t;
}

}  // namespace mjnav::agent
