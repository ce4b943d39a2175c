#pragma once
// NeoNav's trainer (agent/neonav/train.h), internal to agent/neonav/: its state and stages, in
// trainer.cpp (the data and the run), trainer_stages.cpp (the epochs of stages 1 and 2 and the
// goal checker's stage 3, data-parallel) and trainer_checkpoint.cpp (saving, resuming, starting
// from another run).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "agent/common/checkpoint.h"
#include "agent/common/compute_threads.h"
#include "agent/common/data_parallel.h"
#include "agent/common/device.h"
#include "agent/common/model_inputs.h"
#include "agent/common/optimizer_state.h"
#include "agent/common/run_folder.h"
#include "agent/common/training_samples.h"
#include "agent/neonav/goal_checker.h"
#include "agent/neonav/neonav_model.h"
#include "agent/neonav/neonav_run.h"
#include "agent/neonav/train.h"
#include "benchmark/split.h"
#include "core/rng.h"

namespace mjnav::agent::neonav {

namespace fs = std::filesystem;

inline constexpr const char* kCheckpoint = RunFolder::kCheckpoint;
inline constexpr const char* kLogHeader = "stage,epoch,step,loss,recon,kl,ce,pixel,accuracy\n";

/// Where training stands: stage 1 or 2 (3: the goal checker trained too), epochs finished in it.
struct Progress {
  int stage = 1;
  int epoch = 0;
  int stage1_epochs = 0;
  double stage1_accuracy = 0;
};

/// One step's loss terms and correct actions, summed over the ranks (the whole batch's).
struct StepValues {
  double total = 0, recon = 0, kl = 0, ce = 0, pixel = 0, correct = 0;
};

class Trainer {
 public:
  Trainer(const TrainOptions& o, benchmark::Split split)
      : opt_(o), split_(std::move(split)), device_(DeviceNamed(o.device)),
        folder_(o.out_dir, kLogHeader) {
    SetComputeThreads(o.threads);
    torch::manual_seed(o.seed);  // the initial weights come from the seed too
    encoder_ = Encoder(o.model.encoder, o.model.in_channels, o.model.feature);
    heads_ = NeoNavHeads(o.model);
    CheckDeviceAvailable(o.device);
    encoder_->to(device_);
    heads_->to(device_);
    if (o.model.goal_checker > 0) {
      checker_ = MakeGoalChecker(o.model);
      checker_->to(device_);
    }
  }

  TrainReport Run();

 private:
  void LoadData();
  /// The checker's pairs of training scene `k` of `scenes`: every 8th (of 8 or more) is held
  /// out to set its threshold on scenes it has not seen.
  void AddCheckerScene(const dataset::Dataset& d, int k, int scenes, int64_t offset, Rng& rng);
  void SaveCheckpoint(const torch::optim::Optimizer& optimizer, const Progress& p);
  bool LoadCheckpoint(torch::optim::Optimizer* optimizer, Progress& p);
  std::unique_ptr<torch::optim::Optimizer> MakeOptimizer(std::vector<torch::Tensor> params, double lr);
  void Log(const Progress& p, int64_t step, const StepValues& v, double accuracy);
  [[noreturn]] void FailNotFinite(const Progress& p, int64_t step, const StepValues& v);
  bool leader() const { return !dp_ || dp_->leader(); }
  /// The loss terms and `correct` of this rank's rows, summed over the ranks.
  StepValues Gather(const LossTerms& t, double correct, const std::string& where);
  /// Before the optimiser's step: each of its parameters' gradients summed over the ranks.
  void SumGradients(torch::optim::Optimizer& optimizer, const std::string& where);
  /// After it: rank 0's batch-norm running statistics on every rank.
  void ShareBuffers(const std::string& where);

  // One stage-1 epoch over `order`; returns the training accuracy.
  double Stage1Epoch(torch::optim::Optimizer& optimizer, const Progress& p, Rng& rng);
  double Stage1Validation();
  double Stage2Epoch(torch::optim::Optimizer& optimizer, const Progress& p, Rng& rng, double* loss);
  void CacheFeatures();
  /// Stage 3: the goal checker on the frozen features, and its threshold.
  void TrainChecker();
  Json CheckerJson() const;
  /// Stage 1 from another run (--encoder): its encoder, and the classifier stage 1 trained.
  void StartFromRun(const fs::path& run, Progress& p);
  /// --start-from: every weight of a finished run, and its progress through stage 2.
  void StartFromTrained(const fs::path& run, Progress& p);

  struct BatchIndex {
    torch::Tensor state;    // [B] global index of the current state
    torch::Tensor views;    // [B, K] global indices of the K views
    torch::Tensor target;   // [B]
    torch::Tensor next;     // [B] global index of the true next front view
    torch::Tensor prev;     // [B, 7] one-hot
    torch::Tensor action;   // [B, 7] one-hot of the chosen optimal action
    torch::Tensor optimal;  // [B, 7] multi-hot
    torch::Tensor label;    // [B, labels] one-hot of a label goal
  };
  BatchIndex MakeBatch(const std::vector<int>& samples, size_t begin, size_t end, Rng& rng) const;
  /// This rank's rows of a batch every rank made, and their share of it. A rank left without
  /// rows (a last batch smaller than the group) takes row 0 with a share of 0: its gradients
  /// exist, as zeros, like every other rank's.
  struct RankRows {
    BatchIndex x;
    BatchShare share;
    int64_t rows = 0;   ///< real rows (0: the stand-in row)
    int64_t first = 0;  ///< the batch row `x` starts at
  };
  RankRows MyRows(const BatchIndex& full) const;

  TrainOptions opt_;
  benchmark::Split split_;
  torch::Device device_;
  Encoder encoder_{nullptr};
  NeoNavHeads heads_{nullptr};
  GoalChecker checker_{nullptr};
  std::vector<GoalCheckerScene> checker_scenes_;  // the scenes the checker trains on
  LabelledPairs calibration_;                     // natural pairs that set its threshold
  LabelledPairs training_pairs_;                  // the same of the training scenes (fewer than 8)
  std::string calibration_source_;
  GoalCheckerReport checker_report_;
  std::vector<TrainingSample> samples_;
  std::vector<std::vector<int>> sample_views_;  // per sample: K global view indices
  std::vector<int64_t> offset_;                 // per scene: first global state
  std::vector<int> train_, validation_;
  torch::Tensor images_;    // [S_total, C, H, W]
  torch::Tensor features_;  // [S_total, F], stage 2 with a frozen encoder
  RunFolder folder_;
  std::unique_ptr<DataParallel> dp_;
};

/// 1 where the classifier's most probable action is optimal, per row.
torch::Tensor Accuracy(torch::Tensor logits, torch::Tensor optimal);

}  // namespace mjnav::agent::neonav
