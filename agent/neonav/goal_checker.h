#pragma once
// The goal checker (docs/PROTOCOL.md, "The goal checker"), after the NeoNav authors' follow-up
// Enhanced-NeoNav: a binary head that says whether the agent stands in the target's goal
// region. It compares each of the K views at the current node with the target view, feature by
// feature (|f(v) - f(g)| and f(v) * f(g) of unit-length features), so what it learns is "these
// views match the target", not where the trained targets are. It decides stop for NeoNav and
// masks the policy's own stop. Torch lives here: only agent .cpp files and tests include it.

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "benchmark/scene_graph.h"
#include "core/rng.h"
#include "dataset/dataset.h"

namespace mjnav::agent {

class GoalCheckerImpl : public torch::nn::Module {
 public:
  GoalCheckerImpl(int feature, int views, int hidden);
  /// `views` [B, K, F] (view 0 = the heading), `target` [B, F] -> logits [B] of "in the region".
  torch::Tensor forward(torch::Tensor views, torch::Tensor target);

 private:
  torch::nn::Linear compare_{nullptr}, body_{nullptr}, out_{nullptr};
};
TORCH_MODULE(GoalChecker);

/// The pairs of one scene the checker learns from: every state is a target. `in_region[t]`
/// holds the states of t's goal region, `near[t]` the states close to it but outside (its own
/// node's other headings, and locations within `near_m`): the negatives that decide precision.
/// State indices are global (scene offset added); `views` holds each state's K views.
struct GoalCheckerScene {
  std::vector<int64_t> views;  ///< [states * K]
  std::vector<std::vector<int64_t>> in_region, near;
  /// Of the near states, those facing the target's way (in the region's heading band) but
  /// farther than its radius: they see almost the target view, the hardest negatives.
  std::vector<std::vector<int64_t>> looking_alike;
  int64_t offset = 0;
  int64_t states = 0;
};

GoalCheckerScene MakeGoalCheckerScene(const dataset::Dataset& data, int k, int64_t offset, const benchmark::GoalRegion& rule,
                                      double near_m = 2.5);

/// Pairs drawn as the natural (state, target) mix of episodes: for each sampled target, every
/// state within `max_actions` of it, labelled by the goal region. For the threshold and AUCs.
struct LabelledPairs {
  std::vector<int64_t> views;   ///< [pairs * K]: the state's K views, global
  std::vector<int64_t> target;  ///< global
  std::vector<uint8_t> in_region;
};
void AppendNaturalPairs(const dataset::Dataset& data, int k, int64_t offset, const benchmark::GoalRegion& rule, int targets,
                        int max_actions, Rng& rng, LabelledPairs& out);

struct GoalCheckerTraining {
  int steps = 6000;
  int batch = 256;
  double lr = 1e-3;
  /// Shares of the batch: half in the region, these of looking-alike and other near states,
  /// the rest anywhere outside it.
  double alike_share = 1.0 / 6, near_share = 1.0 / 6;
  /// The threshold: the most recall at this precision on the calibration pairs (0: best F1).
  double min_precision = 0;
};

struct GoalCheckerReport {
  double threshold = 0.5;  ///< probability at or above which the checker says "arrived"
  double precision = 0, recall = 0, auc = 0;  ///< on the calibration pairs at the threshold
  int64_t calibration_pairs = 0;
  double final_loss = 0;
};

/// Trains `checker` with a binary cross-entropy on balanced pairs (half in the region; of the
/// rest, half near it and half anywhere), then picks the threshold that maximises F1 on
/// `calibration` (natural pairs of scenes the checker did not train on where there are some).
/// `features` [S_total, F] are the frozen encoder's. `progress` shows a bar when true.
GoalCheckerReport TrainGoalChecker(GoalChecker& checker, const torch::Tensor& features,
                                   const std::vector<GoalCheckerScene>& scenes, const LabelledPairs& calibration,
                                   int k, const GoalCheckerTraining& options, uint64_t seed, bool progress);

/// The checker's probability for each (state, target) pair of global indices, batched.
torch::Tensor GoalCheckerProbabilities(GoalChecker& checker, const torch::Tensor& features,
                                       const torch::Tensor& state_views, const torch::Tensor& targets);

}  // namespace mjnav::agent
