// The two training stages, checkpoints, the CSV log and resuming (agent/neonav/train.h): the
// options, the data and the run; the stages in trainer_stages.cpp, the checkpoints in
// trainer_checkpoint.cpp.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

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
#include "benchmark/task_sampler.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/rng.h"
#include "dataset/dataset_folder.h"
#include "dataset/native_format.h"
#include "agent/neonav/neonav_trainer.h"

namespace mjnav::agent {

namespace fs = std::filesystem;

Json TrainOptions::ToJson() const {
  Json j = {{"data_dir", data_dir}, {"split_file", split_file}, {"modality", modality},
          {"optimizer", optimizer}, {"stage1_lr", stage1_lr}, {"stage2_lr", stage2_lr},
          {"momentum", momentum}, {"batch", batch}, {"stage1_accuracy", stage1_accuracy},
          {"stage1_epochs", stage1_epochs}, {"stage2_epochs", stage2_epochs},
          {"validation_fraction", validation_fraction}, {"joint", joint}, {"stop_label", stop_label}, {"seed", seed},
          {"threads", threads}};
  if (model.goal == "label") j["semantic_steps"] = semantic_steps;  // runs from before label goals resume
  // Runs from before these options resume: each is written only when set.
  if (stop_weight != 1.0) j["stop_weight"] = stop_weight;
  if (!encoder_run.empty()) j["encoder_run"] = encoder_run;
  if (!start_run.empty()) j["start_run"] = start_run;
  if (stage1_samples > 0) j["stage1_samples"] = stage1_samples;
  if (model.goal_checker > 0) {
    j["checker_steps"] = checker_steps;
    j["checker_precision"] = checker_precision;
  }
  // The summation order depends on the ranks, as on --threads: resume with the same world size.
  if (ranks.world > 1) j["world_size"] = ranks.world;
  return j;
}

void TrainOptions::Validate() const {
  model.Validate();
  MJNAV_CHECK(device == "cpu" || device == "cuda", "--device: '" << device << "' (expected cpu or cuda)");
  MJNAV_CHECK(optimizer == "sgd" || optimizer == "adam", "--optimizer: '" << optimizer << "' (expected sgd or adam)");
  // Written so that NaN fails every check (each comparison with NaN is false).
  MJNAV_CHECK(std::isfinite(stage1_lr) && std::isfinite(stage2_lr) && stage1_lr > 0 && stage2_lr > 0,
              "learning rates must be positive and finite");
  MJNAV_CHECK(std::isfinite(momentum) && momentum >= 0 && momentum < 1, "momentum must be in [0, 1)");
  MJNAV_CHECK(batch >= 1, "--batch: " << batch << " is not positive");
  MJNAV_CHECK(stage1_epochs >= 0 && stage2_epochs >= 0 && stage1_epochs <= kMaxEpochs &&
                  stage2_epochs <= kMaxEpochs,
              "epoch limits must be in [0, " << kMaxEpochs << "]");
  MJNAV_CHECK(stage1_accuracy >= 0 && stage1_accuracy <= 1,
              "--stage1-accuracy: " << stage1_accuracy << " is not in [0, 1]");
  MJNAV_CHECK(threads >= 1 && threads <= 256, "--threads: " << threads << " is not in [1, 256]");
  MJNAV_CHECK(stop_label == "goal-region" || stop_label == "facing" || stop_label == "target",
              "--stop-label: '" << stop_label << "' (expected goal-region, facing or target)");
  MJNAV_CHECK(std::isfinite(stop_weight) && stop_weight > 0 && stop_weight <= 1000,
              "--stop-weight: " << stop_weight << " is not in (0, 1000]");
  MJNAV_CHECK(dist_timeout_s >= 1 && dist_timeout_s <= 86400,
              "--dist-timeout: " << dist_timeout_s << " is not in [1, 86400] seconds");
  MJNAV_CHECK(checker_precision >= 0 && checker_precision < 1, "--checker-precision: " << checker_precision << " is not in [0, 1)");
  MJNAV_CHECK(checker_steps >= 1 && checker_steps <= 10000000, "--checker-steps: " << checker_steps << " is not in [1, 10000000]");
  MJNAV_CHECK(encoder_run.empty() || start_run.empty(), "--encoder and --start-from: give one (--start-from takes the encoder too)");
  MJNAV_CHECK(stage1_samples >= 0, "--stage1-samples: " << stage1_samples << " is negative");
  MJNAV_CHECK(semantic_steps >= 0 && semantic_steps <= 1000, "--semantic-steps: " << semantic_steps << " is out of range");
  MJNAV_CHECK(model.goal != "label" || model.labels == int(benchmark::SemanticCategories().size()),
              "model labels: " << model.labels << ", the semantic suite has " << benchmark::SemanticCategories().size());
  MJNAV_CHECK(validation_fraction >= 0 && validation_fraction < 1,
              "validation fraction must be in [0, 1)");
  MJNAV_CHECK(ChannelsOf(modality) == model.in_channels,
              "--modality " << modality << " has " << ChannelsOf(modality) << " channels, the model "
                            << model.in_channels);
}

namespace neonav {

std::unique_ptr<torch::optim::Optimizer> Trainer::MakeOptimizer(std::vector<torch::Tensor> params, double lr) {
  if (opt_.optimizer == "adam")
    return std::make_unique<torch::optim::Adam>(params, torch::optim::AdamOptions(lr));
  return std::make_unique<torch::optim::SGD>(params, torch::optim::SGDOptions(lr).momentum(opt_.momentum));
}

void Trainer::LoadData() {
  benchmark::Split& split = split_;
  benchmark::CheckSplit(split, opt_.split_file, opt_.data_dir);
  auto files = dataset::ListDatasetFiles(opt_.data_dir);
  std::vector<torch::Tensor> images;
  int64_t total = 0;
  for (size_t k = 0; k < split.train.size(); ++k) {
    const std::string& scene = split.train[k];
    dataset::Dataset d = dataset::ReadDataset(files[scene]);
    CheckModelViews(d, opt_.model.views, files[scene].string());
    images.push_back(ModelInputs(d, opt_.modality, files[scene].string()));
    offset_.push_back(total);
    std::vector<int> targets;
    for (const auto& t : split.targets[scene]) targets.push_back(t.state);
    Rng rng = ChildRng(opt_.seed, 1000003 + k);
    SampleOptions sampling;
    sampling.stop_in_goal_region = opt_.stop_label != "target";
    // facing: within the region's radius with the target view's heading (less than half a
    // rotation off); elsewhere in the region the label is the rotation towards it.
    if (opt_.stop_label == "facing") sampling.stop_region.angle_deg = 180.0 / d.grid.views;
    const bool labels = opt_.model.goal == "label";
    const std::vector<TrainingSample> made =
        labels ? MakeLabelSamples(d, int(k), benchmark::SemanticCategories(), sampling, opt_.semantic_steps, rng)
               : MakeTrainingSamples(d, int(k), targets, sampling, rng);
    if (checker_) AddCheckerScene(d, int(k), int(split.train.size()), total, rng);
    for (const TrainingSample& x : made) {
      std::vector<int> views = NodeViews(d, x.state, opt_.model.views);  // FrontView: view 0
      for (int& v : views) v += int(total);
      samples_.push_back(x);
      sample_views_.push_back(views);
    }
    total += d.num_states();
  }
  if (opt_.model.goal == "label") {
    MJNAV_CHECK(!samples_.empty(), opt_.split_file << ": no training scene has a view of " << benchmark::SemanticCategoryList()
                                                   << " (the label goals NeoNav-Semantic trains on)");
  }
  if (checker_ && calibration_.target.empty()) {
    calibration_ = std::move(training_pairs_);
    calibration_source_ = "its training houses (fewer than 8: none held out)";
  }
  images_ = torch::cat(images, 0);
  MJNAV_CHECK(images_.size(2) == opt_.model.image_size && images_.size(3) == opt_.model.image_size,
              opt_.data_dir << ": images are " << images_.size(3) << "x" << images_.size(2)
                            << ", the model takes " << opt_.model.image_size);
  // A seeded validation share of the samples, for stage 1's stopping rule.
  std::vector<int> order(samples_.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  Rng rng = ChildRng(opt_.seed, 424242);
  Shuffle(order, rng);
  size_t held = size_t(opt_.validation_fraction * order.size());
  validation_.assign(order.begin(), order.begin() + held);
  train_.assign(order.begin() + held, order.end());
  std::sort(train_.begin(), train_.end());
  MJNAV_CHECK(!train_.empty(), opt_.split_file << ": no training samples (no target can be reached)");
}

void Trainer::AddCheckerScene(const dataset::Dataset& d, int k, int scenes, int64_t offset, Rng& rng) {
  constexpr int kCalibrationTargets = 64, kCalibrationActions = 16;
  const benchmark::GoalRegion rule;  // the bench's defaults, as the stop labels
  const bool held_out = scenes >= 8 && k % 8 == 7;
  if (held_out) {
    AppendNaturalPairs(d, opt_.model.views, offset, rule, kCalibrationTargets, kCalibrationActions, rng, calibration_);
    calibration_source_ = "held-out training houses (every 8th)";
    return;
  }
  checker_scenes_.push_back(MakeGoalCheckerScene(d, opt_.model.views, offset, rule));
  if (scenes < 8)
    AppendNaturalPairs(d, opt_.model.views, offset, rule, kCalibrationTargets, kCalibrationActions, rng, training_pairs_);
}

TrainReport Trainer::Run() {
  opt_.Validate();
  // The data and the checkpoint are checked before the run folder is touched.
  LoadData();
  Progress p;
  bool resumed = false;
  if (opt_.resume) {
    // Weights and progress first; the optimiser state once the stage's optimiser exists.
    Progress probe;
    resumed = LoadCheckpoint(nullptr, probe);
    if (resumed) p = probe;
  }
  // The ranks meet and check each other (the same options, and the same checkpoint to resume)
  // before anything is written.
  Json group_config = opt_.ToJson();
  group_config["resume_from"] = {{"stage", p.stage}, {"epoch", p.epoch}};
  dp_ = std::make_unique<DataParallel>(opt_.ranks, group_config, std::chrono::seconds(opt_.dist_timeout_s));
  // Another run's stage 1 is loaded (and checked) before the run folder is touched too.
  if (!opt_.encoder_run.empty() && p.stage == 1 && p.epoch == 0) StartFromRun(opt_.encoder_run, p);
  const bool started_from_trained = !opt_.start_run.empty() && p.stage == 1 && p.epoch == 0;
  if (started_from_trained) StartFromTrained(opt_.start_run, p);
  dp_->BroadcastModules({encoder_.get(), heads_.get()}, "the initial weights from rank 0");
  if (leader()) {  // rank 0 alone writes the run folder
    if (opt_.resume && resumed) std::printf("resuming from stage %d after epoch %d\n", p.stage, p.epoch);
    // The log keeps the steps of the epochs the checkpoint holds; without a checkpoint nothing
    // is kept: rows a killed first epoch logged go too.
    folder_.Start(opt_.resume, resumed, p.stage, p.epoch);
  }
  TrainReport report;
  report.samples = int64_t(samples_.size());
  if (leader()) {
    std::printf("training %s (%s preset, %s, K=%d) on %zu samples (%zu for stage-1 validation)%s\n",
                opt_.model.goal == "label" ? "NeoNav-Semantic" : "NeoNav", opt_.model.preset.c_str(),
                opt_.modality.c_str(), opt_.model.views, samples_.size(), validation_.size(),
                dp_->world() > 1 ? (", " + std::to_string(dp_->world()) + " ranks of " +
                                    std::to_string(opt_.batch / dp_->world()) + "-" +
                                    std::to_string((opt_.batch + dp_->world() - 1) / dp_->world()) + " rows each")
                                       .c_str()
                                 : "");
    std::fflush(stdout);
  }

  // Stage 1: encoder + classifier.
  if (p.stage == 1) {
    std::vector<torch::Tensor> params = encoder_->parameters();
    for (auto& t : heads_->parameters()) params.push_back(t);
    auto optimizer = MakeOptimizer(params, opt_.stage1_lr);
    if (resumed && p.epoch > 0) LoadCheckpoint(optimizer.get(), p);
    bool reached = p.epoch > 0 && p.stage1_accuracy >= opt_.stage1_accuracy;
    while (!reached && p.epoch < opt_.stage1_epochs) {
      torch::manual_seed(opt_.seed * 7919 + 1000 + p.epoch);
      Rng rng = ChildRng(opt_.seed, 100000 + p.epoch);
      double train_acc = Stage1Epoch(*optimizer, p, rng);
      p.stage1_accuracy = Stage1Validation();
      ++p.epoch;
      if (leader())
        std::printf("stage 1 epoch %d: train accuracy %.3f, validation accuracy %.3f\n", p.epoch, train_acc,
                    p.stage1_accuracy);
      std::fflush(stdout);
      reached = p.stage1_accuracy >= opt_.stage1_accuracy;
      SaveCheckpoint(*optimizer, p);
    }
    p.stage1_epochs = p.epoch;
    p.stage = 2;
    p.epoch = 0;
    SaveCheckpoint(*optimizer, p);
  }
  report.stage1_epochs = p.stage1_epochs;
  report.stage1_validation_accuracy = p.stage1_accuracy;

  // Stage 2: the whole model; the encoder frozen with cached features unless --joint.
  std::vector<torch::Tensor> params = heads_->parameters();
  if (opt_.joint)
    for (auto& t : encoder_->parameters()) params.push_back(t);
  auto optimizer = MakeOptimizer(params, opt_.stage2_lr);
  if (resumed && p.stage >= 2 && p.epoch > 0) LoadCheckpoint(optimizer.get(), p);
  if (p.stage == 3 && p.epoch < opt_.stage2_epochs) p.stage = 2;  // more stage-2 epochs: the checker trains again
  if (started_from_trained) SaveCheckpoint(*optimizer, p);  // the run holds its weights whatever follows
  if (!opt_.joint) CacheFeatures();
  double loss = 0, accuracy = 0;
  while (p.epoch < opt_.stage2_epochs) {
    torch::manual_seed(opt_.seed * 7919 + 2000 + p.epoch);
    Rng rng = ChildRng(opt_.seed, 200000 + p.epoch);
    auto t0 = std::chrono::steady_clock::now();
    accuracy = Stage2Epoch(*optimizer, p, rng, &loss);
    ++p.epoch;
    ++report.stage2_epochs_here;
    if (leader())
      std::printf("stage 2 epoch %d: loss %.4f, action accuracy %.3f, %.0f samples/s\n", p.epoch, loss,
                  accuracy, samples_.size() / SecondsSince(t0));
    std::fflush(stdout);
    SaveCheckpoint(*optimizer, p);
  }
  if (checker_ && p.stage == 2) {
    if (opt_.joint) CacheFeatures();  // the encoder the checker will see
    TrainChecker();
    p.stage = 3;
    SaveCheckpoint(*optimizer, p);
  }
  report.goal_checker = bool(checker_);
  report.checker_threshold = checker_report_.threshold;
  report.checker_precision = checker_report_.precision;
  report.checker_recall = checker_report_.recall;
  report.checker_auc = checker_report_.auc;
  report.checker_calibration = calibration_source_;
  report.stage2_epochs = p.epoch;
  report.final_loss = loss;
  report.train_accuracy = accuracy;
  return report;
}

}  // namespace neonav

TrainReport Train(const TrainOptions& options) {
  TrainOptions o = options;
  benchmark::Split split = benchmark::ReadTrainingSplit(o.split_file);
  if (o.model.views == 0) {  // K of the data
    auto files = dataset::ListDatasetFiles(o.data_dir);
    MJNAV_CHECK(files.count(split.train.front()),
                o.split_file << ": scene '" << split.train.front() << "' is not in " << o.data_dir);
    o.model.views = dataset::DatasetReader(files[split.train.front()]).meta().grid.views;
  }
  o.Validate();  // before the trainer sets torch's thread count from it
  return neonav::Trainer(o, std::move(split)).Run();
}

}  // namespace mjnav::agent
