#pragma once
// NeoNav in LibTorch (DESIGN.md section 5): everything but the shared encoder
// (agent/common/encoder.h), and its loss. Torch lives in this header: only the agent's .cpp
// files and its tests include it; the rest of mjnav uses torch-free facades.

#include <torch/torch.h>

#include "agent/common/encoder.h"
#include "agent/neonav/model_config.h"

namespace mjnav::agent {

/// Everything but the encoder: q(z|x,g), the prior p(z|x,a), the generator of the NEO feature
/// (and, optionally, of an image), and the action classifier q(a|x, x_hat, a_prev).
class NeoNavHeadsImpl : public torch::nn::Module {
 public:
  explicit NeoNavHeadsImpl(const ModelConfig& config);

  struct Output {
    torch::Tensor logits;             ///< [B, 7]
    torch::Tensor mu_q, logvar_q;     ///< [B, latent]
    torch::Tensor mu_p, logvar_p;     ///< [B, latent]; zeros for the standard prior
    torch::Tensor neo_feature;        ///< f'(x_hat), [B, feature]
    torch::Tensor image;              ///< [B, C, 64, 64] when the pixel decoder is on
  };
  /// `views` [B, K, F] (view 0 = the heading), `target` [B, F] (label goals: [B, labels]
  /// one-hot), `prev_action` [B, 7] one-hot
  /// (zeros at the start), `action` [B, 7] one-hot of the optimal action the prior is
  /// conditioned on (training). `sample` draws z with the reparameterisation; else z = mean.
  /// `noise` [B, latent]: the reparameterisation's standard normal draws (a data-parallel rank
  /// passes its rows of the whole batch's); undefined: drawn here.
  Output forward(torch::Tensor views, torch::Tensor target, torch::Tensor prev_action,
                 torch::Tensor action, bool sample, torch::Tensor noise = {});
  /// Stage 1: the classifier on the true next front feature instead of the imagined one.
  torch::Tensor ClassifyWithNext(torch::Tensor front, torch::Tensor next, torch::Tensor prev_action);
  /// Action probabilities for acting: z = mean of q, no image.
  torch::Tensor Act(torch::Tensor views, torch::Tensor target, torch::Tensor prev_action);

  const ModelConfig& config() const { return config_; }

 private:
  torch::Tensor Classify(torch::Tensor front, torch::Tensor neo, torch::Tensor prev_action);
  ModelConfig config_;
  torch::nn::Linear goal_embed_{nullptr};  ///< label goals: one-hot -> feature
  torch::nn::Linear q_view_{nullptr};
  torch::nn::Sequential q_body_{nullptr};
  torch::nn::Linear q_mu_{nullptr}, q_logvar_{nullptr};
  torch::nn::Linear p_front_{nullptr}, p_action_{nullptr}, p_body_{nullptr}, p_mu_{nullptr},
      p_logvar_{nullptr};
  torch::nn::Sequential generator_{nullptr};
  torch::nn::Sequential decoder_{nullptr};
  torch::nn::Linear c_action_{nullptr};
  torch::nn::Sequential classifier_{nullptr};
};
TORCH_MODULE(NeoNavHeads);

/// KL(N(mu_q, exp(logvar_q)) || N(mu_p, exp(logvar_p))) per row, summed over dimensions in
/// log space (no product of 400 variances).
torch::Tensor GaussianKl(torch::Tensor mu_q, torch::Tensor logvar_q, torch::Tensor mu_p,
                         torch::Tensor logvar_p);

/// -log of the probability the classifier gives to the set of optimal actions, per row.
torch::Tensor MultiHotCrossEntropy(torch::Tensor logits, torch::Tensor optimal_mask);

/// The mean of per-row losses with the rows whose label is `stop` (in the goal region) weighted
/// `stop_weight` and the others 1: stop is a rare class (a few % of the samples).
torch::Tensor StopWeightedMean(torch::Tensor rows, torch::Tensor optimal_mask, double stop_weight);

struct LossTerms {
  torch::Tensor total, recon, kl, ce, pixel;
};

/// One rank's part of a data-parallel batch (agent/common/data_parallel.h): its rows' share of the
/// batch, and its share of the stop-weighted rows' weight. Each term, scaled by its share,
/// sums over the ranks to the whole batch's mean. 1 and 1: the whole batch.
struct BatchShare {
  double rows = 1.0;
  double stop = 1.0;
};

/// J = alpha * recon + beta * KL + gamma * CE (+ alpha * pixel loss with the decoder), batch
/// means (CE: StopWeightedMean), each scaled by `share`. `next_feature` [B, F] is f of the true
/// next front view; `next_image` may be undefined.
LossTerms NeoNavLoss(const ModelConfig& config, const NeoNavHeadsImpl::Output& out,
                     torch::Tensor next_feature, torch::Tensor optimal_mask,
                     torch::Tensor next_image = {}, double stop_weight = 1.0, const BatchShare& share = {});

/// `term` times `share`, untouched when the share is 1 (so one rank computes what it always did).
torch::Tensor Scaled(torch::Tensor term, double share);

}  // namespace mjnav::agent
