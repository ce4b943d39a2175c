#pragma once
// Training NeoNav in two stages (paper section 3; DESIGN.md section 5), without torch in this
// header so the command line can include it.
//
// Stage 1 trains the encoder and the action classifier with cross-entropy on
// (f(x), f(x_next_gt), a_prev) until the validation action accuracy reaches a threshold or an
// epoch limit. Stage 2 trains the whole model; by default (CPU) with the encoder frozen and
// every view's feature cached once, `joint` fine-tunes end to end.
//
// RUN_DIR holds checkpoint.pt (weights, optimiser state and the full configuration, written
// atomically after every epoch), run.json (the same configuration and progress, readable) and
// log.csv (every loss term per step). With a goal checker, stage 3 trains it on the frozen
// features after stage 2 and sets its threshold (agent/neonav/goal_checker.h).

#include <cstdint>
#include <filesystem>
#include <string>

#include "agent/neonav/model_config.h"
#include "core/ranks.h"

namespace mjnav::agent {

/// Most epochs a stage may be given (a checkpoint claiming more is refused).
constexpr int kMaxEpochs = 100000;

struct TrainOptions {
  std::string data_dir;
  std::string split_file;
  std::string out_dir;
  std::string modality = "depth";  ///< depth, rgb or rgbd
  ModelConfig model;               ///< from a preset, with the ablation switches applied
  std::string device = "cpu";      ///< cpu or cuda
  std::string optimizer = "sgd";   ///< sgd (the paper's, momentum 0.9) or adam
  double stage1_lr = 1e-4;         ///< the paper's rates
  double stage2_lr = 1e-5;
  double momentum = 0.9;
  int batch = 64;
  double stage1_accuracy = 0.7;    ///< validation action accuracy that ends stage 1
  int stage1_epochs = 30;          ///< stage 1 ends here at the latest
  int stage2_epochs = 10;
  double validation_fraction = 0.1;
  bool joint = false;              ///< stage 2 end to end (encoder not frozen)
  std::string stop_label = "goal-region";  ///< goal-region or target (the paper's), SampleOptions
  /// Weight of the samples labelled stop in the cross-entropy (the rest 1): stop is a few % of
  /// the samples (docs/PROTOCOL.md, "Learning to stop").
  double stop_weight = 1.0;
  /// A NeoNav run whose stage 1 (encoder and action classifier) this run starts from, skipping
  /// its own: the ablations and the runs of one modality share one pretrained encoder. "" = none.
  std::string encoder_run;
  /// A finished NeoNav run whose weights (stages 1 and 2) this run starts from, to add what its
  /// config adds (a goal checker, acting by sampling) without training the rest again; stage 2
  /// continues only past that run's epochs. The model configs must agree otherwise. "" = none.
  std::string start_run;
  /// Stage 1: samples per epoch, a fresh seeded draw each epoch (0 = every training sample).
  int stage1_samples = 0;
  /// With a goal checker (model.goal_checker > 0): its training steps, after stage 2 ("stage 3").
  int checker_steps = 6000;
  /// Its threshold: the most recall at this precision on the calibration pairs (0: best F1).
  double checker_precision = 0;
  int semantic_steps = 5;          ///< label goals: stop within this many actions of a view (the suite's)
  uint64_t seed = 0;
  /// Torch's intra-op threads. Part of the run's config: the summation order of the parallel
  /// kernels depends on it, so the same seed gives the same weights only with the same count.
  int threads = 2;
  bool resume = false;
  /// This process's place in a data-parallel group (docs/SCALING.md): every rank takes its rows
  /// of each --batch, gradients are summed, rank 0 writes the run folder. One of one by default.
  RankInfo ranks;
  /// Seconds the ranks wait for each other (joining, every collective) before giving up.
  int dist_timeout_s = 300;

  /// Everything that must match for --resume, as JSON (the data and options, not the paths).
  Json ToJson() const;
  void Validate() const;
};

struct TrainReport {
  int stage1_epochs = 0;
  double stage1_validation_accuracy = 0;
  int stage2_epochs = 0;
  int stage2_epochs_here = 0;  ///< of them trained by this call (not resumed or started from)
  double final_loss = 0;
  double train_accuracy = 0;  ///< of the last stage-2 epoch on its training samples
  int64_t samples = 0;        ///< training samples (all targets of all training scenes)
  bool goal_checker = false;
  double checker_threshold = 0, checker_precision = 0, checker_recall = 0, checker_auc = 0;
  std::string checker_calibration;  ///< which pairs set the threshold
};

/// Runs (or resumes) training; progress on stderr, one line per epoch on stdout.
TrainReport Train(const TrainOptions& options);

}  // namespace mjnav::agent
