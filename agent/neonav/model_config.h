#pragma once
// NeoNav's configuration (DESIGN.md section 5): every width, the latent size, K, the input
// channels, the ablation switches and the loss weights. Plain struct, JSON round trip, and a
// comparison that names the first differing field (for checkpoints). No torch here.

#include <string>
#include <vector>

#include "agent/common/modality.h"
#include "core/json_io.h"

namespace mjnav::agent {

struct ModelConfig {
  std::string preset = "cpu";        ///< "cpu" or "paper" (what the widths came from)
  std::string encoder = "compact";   ///< "resnet50" (paper, from scratch) or "compact"
  int views = 4;                     ///< K views at the current node (1 = FrontView ablation)
  int in_channels = 2;               ///< depth + validity mask 2, RGB 3, RGB-D 5
  int image_size = 64;
  int feature = 256;                 ///< f(x) width (2048 for ResNet-50)
  int view_fc = 128;                 ///< shared FC per feature in q(z|x,g)
  std::vector<int> q_layers = {512, 256, 256, 128};  ///< FC widths after concatenating K + 1
  int latent = 64;                   ///< z dimension (400 in the paper)
  int prior_fc = 128;                ///< p(z|x,a): front-feature FC and action FC width
  int gen_hidden = 128;              ///< generator FC latent -> hidden -> feature
  int action_fc = 64;                ///< classifier: FC of the previous action
  std::vector<int> classifier_layers = {256, 128, 64};  ///< then 7
  bool generate = true;              ///< false = NoGen: no sampling, no KL
  std::string prior = "mop";         ///< "mop" (mixture of posteriors p(z|x,a)) or "standard" N(0, I)
  bool pixel_decoder = false;        ///< the paper's full generator: 5 transposed convs to an image
  /// "view": the goal is a target view's feature; "label": a one-hot semantic label of
  /// `labels` classes (NeoNav-Semantic, paper "Navigation driven by semantic labels"),
  /// embedded by an FC to a feature in its place.
  std::string goal = "view";
  int labels = 5;
  /// Width of the goal checker's layers (agent/neonav/goal_checker.h), which then decides stop; 0 =
  /// none, the paper's NeoNav (its classifier's stop).
  int goal_checker = 0;
  /// How the benchmark takes its action: "argmax" (the most probable, the paper's) or "sample"
  /// (drawn from the probabilities: a policy unsure on new targets explores instead of looping).
  std::string act = "argmax";
  double alpha = 0.01;               ///< weight of the reconstruction loss
  double beta = 1e-4;                ///< weight of the KL term
  double gamma = 1.0;                ///< weight of the action cross-entropy

  /// "paper": ResNet-50 and the paper's widths; "cpu": the compact encoder and narrower layers
  /// of the same shape. Throws for another name.
  static ModelConfig Preset(const std::string& name);
  void Validate() const;
  Json ToJson() const;
  static ModelConfig FromJson(const JsonField& f);
  /// The agent's name in tables: "NeoNav" or its ablation (NeoNav-FrontView, -NoGen, -NoMoP),
  /// -Semantic for label goals, then the input when not depth and the preset, e.g.
  /// "NeoNav-NoGen (RGB, cpu)"; "+GC" after the ablation with a goal checker, "sampled" before the preset
  /// when it acts by sampling.
  std::string AgentName() const;
  /// "" when equal, else "FIELD: A here, B there" for the first field that differs.
  std::string FirstDifference(const ModelConfig& other) const;
};

}  // namespace mjnav::agent
