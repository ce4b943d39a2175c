// The two training stages, checkpoints, the CSV log and resuming (agent/neonav/train.h).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "agent/common/checkpoint.h"
#include "agent/common/compute_threads.h"
#include "agent/common/data_parallel.h"
#include "agent/common/model_inputs.h"
#include "agent/common/optimizer_state.h"
#include "agent/common/training_log.h"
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

namespace {

constexpr const char* kCheckpoint = "checkpoint.pt";
constexpr const char* kRunJson = "run.json";
constexpr const char* kLog = "log.csv";
constexpr const char* kLogHeader = "stage,epoch,step,loss,recon,kl,ce,pixel,accuracy\n";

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
      : opt_(o), split_(std::move(split)), device_(o.device == "cuda" ? torch::kCUDA : torch::kCPU), run_(o.out_dir),
        log_(run_ / kLog, kLogHeader) {
    SetComputeThreads(o.threads);
    torch::manual_seed(o.seed);  // the initial weights come from the seed too
    encoder_ = Encoder(o.model.encoder, o.model.in_channels, o.model.feature);
    heads_ = NeoNavHeads(o.model);
    if (o.device == "cuda")
      MJNAV_CHECK(torch::cuda::is_available(), "--device cuda: no CUDA device (this LibTorch is CPU-only, or no GPU)");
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
  void TrimLog(const Progress& p, bool resumed);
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
  fs::path run_;
  std::vector<TrainingSample> samples_;
  std::vector<std::vector<int>> sample_views_;  // per sample: K global view indices
  std::vector<int64_t> offset_;                 // per scene: first global state
  std::vector<int> train_, validation_;
  torch::Tensor images_;    // [S_total, C, H, W]
  torch::Tensor features_;  // [S_total, F], stage 2 with a frozen encoder
  TrainingLog log_;
  std::unique_ptr<DataParallel> dp_;
};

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
    if (opt_.stop_label == "facing") sampling.stop_angle_deg = 180.0 / d.grid.views;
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
  const GoalRegionRule rule;  // the bench's defaults, as the stop labels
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

Trainer::BatchIndex Trainer::MakeBatch(const std::vector<int>& samples, size_t begin, size_t end,
                                       Rng& rng) const {
  // Plain buffers first: element-wise tensor indexing from C++ costs a dispatch per element.
  const int64_t b = int64_t(end - begin), k = opt_.model.views;
  std::vector<int64_t> state(b), views(b * k), target(b), next(b);
  std::vector<float> prev(b * 7, 0.f), action(b * 7, 0.f), optimal(b * 7, 0.f);
  const int64_t labels = opt_.model.labels;
  std::vector<float> label(size_t(b * labels), 0.f);
  int choices[kNumActions];
  for (int64_t i = 0; i < b; ++i) {
    const int id = samples[begin + i];
    const TrainingSample& s = samples_[id];
    const int64_t base = offset_[s.scene];
    state[i] = base + s.state;
    for (int64_t v = 0; v < k; ++v) views[i * k + v] = sample_views_[id][v];
    target[i] = base + (s.target >= 0 ? s.target : s.state);  // a label goal's is not used
    if (s.label >= 0) label[size_t(i * labels + s.label)] = 1;
    int n = 0;
    for (int a = 0; a < kNumActions; ++a)
      if (s.IsOptimal(a)) {
        choices[n++] = a;
        optimal[i * 7 + a] = 1;
      }
    const int chosen = choices[UniformInt(rng, n)];
    action[i * 7 + chosen] = 1;
    next[i] = base + s.next_view[chosen];
    if (s.prev_action >= 0) prev[i * 7 + s.prev_action] = 1;
  }
  auto longs = [](std::vector<int64_t>& v) { return torch::from_blob(v.data(), {int64_t(v.size())}, torch::kLong).clone(); };
  auto rows = [b](std::vector<float>& v) { return torch::from_blob(v.data(), {b, 7}, torch::kFloat).clone(); };
  BatchIndex x;
  x.state = longs(state);
  x.views = longs(views).reshape({b, k});
  x.target = longs(target);
  x.next = longs(next);
  x.prev = rows(prev);
  x.action = rows(action);
  x.optimal = rows(optimal);
  x.label = torch::from_blob(label.data(), {b, labels}, torch::kFloat).clone();
  return x;
}

Trainer::RankRows Trainer::MyRows(const BatchIndex& full) const {
  const int64_t b = full.state.size(0);
  if (!dp_ || dp_->world() == 1) return {full, {}, b, 0};
  auto [first, last] = dp_->Rows(b);
  RankRows mine;
  mine.rows = last - first;
  mine.first = mine.rows > 0 ? first : 0;
  const int64_t n = std::max<int64_t>(mine.rows, 1);
  auto rows = [&](const torch::Tensor& t) { return t.narrow(0, mine.first, n); };
  mine.x = {rows(full.state), rows(full.views), rows(full.target), rows(full.next),
            rows(full.prev), rows(full.action), rows(full.optimal), rows(full.label)};
  // The stop-weighted mean's weights: 1, or --stop-weight for rows labelled stop.
  torch::Tensor w = 1 + (opt_.stop_weight - 1) * full.optimal.select(1, kStop).to(torch::kDouble);
  mine.share.rows = double(mine.rows) / double(b);
  mine.share.stop = mine.rows > 0 ? w.narrow(0, mine.first, mine.rows).sum().item<double>() / w.sum().item<double>() : 0.0;
  return mine;
}

StepValues Trainer::Gather(const LossTerms& t, double correct, const std::string& where) {
  torch::Tensor v = torch::tensor({t.total.item<double>(), t.recon.item<double>(), t.kl.item<double>(),
                                   t.ce.item<double>(), t.pixel.item<double>(), correct}, torch::kDouble);
  if (dp_) dp_->Sum(v, where);
  const double* x = v.data_ptr<double>();
  return {x[0], x[1], x[2], x[3], x[4], x[5]};
}

void Trainer::SumGradients(torch::optim::Optimizer& optimizer, const std::string& where) {
  if (!dp_ || dp_->world() == 1) return;
  std::vector<torch::Tensor> params;
  for (auto& group : optimizer.param_groups())
    for (auto& p : group.params()) params.push_back(p);
  dp_->SumGradients(params, where);
}

void Trainer::ShareBuffers(const std::string& where) {
  if (!dp_ || dp_->world() == 1) return;
  std::vector<torch::Tensor> buffers;
  for (auto& b : encoder_->buffers()) buffers.push_back(b);
  for (auto& b : heads_->buffers()) buffers.push_back(b);
  dp_->Broadcast(buffers, where);
}

torch::Tensor Accuracy(torch::Tensor logits, torch::Tensor optimal) {
  torch::Tensor best = logits.argmax(1, true);
  return optimal.gather(1, best).squeeze(1);
}

double Trainer::Stage1Epoch(torch::optim::Optimizer& optimizer, const Progress& p, Rng& rng) {
  std::vector<int> order = train_;
  Shuffle(order, rng);
  if (opt_.stage1_samples > 0 && size_t(opt_.stage1_samples) < order.size()) order.resize(size_t(opt_.stage1_samples));
  encoder_->train();
  heads_->train();
  ProgressBar bar("stage 1 epoch " + std::to_string(p.epoch + 1), int64_t(order.size()), "samples", leader());
  double correct = 0;
  int64_t step = int64_t(p.epoch) * int64_t((order.size() + opt_.batch - 1) / opt_.batch);
  for (size_t begin = 0; begin < order.size(); begin += opt_.batch, ++step) {
    size_t end = std::min(order.size(), begin + size_t(opt_.batch));
    // Every rank makes the whole batch (the same draws), then takes its rows.
    const RankRows mine = MyRows(MakeBatch(order, begin, end, rng));
    const BatchIndex& x = mine.x;
    const int64_t b = x.state.size(0);
    const std::string where = "stage 1 epoch " + std::to_string(p.epoch + 1) + " step " + std::to_string(step);
    torch::Tensor pair = images_.index_select(0, torch::cat({x.state, x.next})).to(device_);
    torch::Tensor f = encoder_->forward(pair);
    torch::Tensor logits = heads_->ClassifyWithNext(f.narrow(0, 0, b), f.narrow(0, b, b), x.prev.to(device_));
    LossTerms t;
    t.ce = Scaled(StopWeightedMean(MultiHotCrossEntropy(logits, x.optimal.to(device_)), x.optimal.to(device_), opt_.stop_weight),
                  mine.share.stop);
    t.total = t.ce;
    t.recon = t.kl = t.pixel = torch::zeros({});
    const double acc = mine.rows > 0 ? Accuracy(logits.detach().cpu(), x.optimal).sum().item<double>() : 0.0;
    const StepValues v = Gather(t, acc, where);
    if (!std::isfinite(v.total)) FailNotFinite(p, step, v);
    optimizer.zero_grad();
    t.total.backward();
    SumGradients(optimizer, where);
    optimizer.step();
    ShareBuffers(where);
    correct += v.correct;
    Log(p, step, v, v.correct / double(end - begin));
    bar.Update(int64_t(end));
    char note[64];
    std::snprintf(note, sizeof note, "ce %.3f acc %.2f", v.ce, correct / end);
    bar.SetNote(note);
  }
  bar.Finish();
  return correct / order.size();
}

double Trainer::Stage1Validation() {
  if (validation_.empty()) return 0;
  torch::NoGradGuard no_grad;
  encoder_->eval();
  heads_->eval();
  Rng rng = ChildRng(opt_.seed, 525252);
  double correct = 0;
  for (size_t begin = 0; begin < validation_.size(); begin += 256) {
    size_t end = std::min(validation_.size(), begin + 256);
    const RankRows mine = MyRows(MakeBatch(validation_, begin, end, rng));
    if (mine.rows == 0) continue;
    const BatchIndex& x = mine.x;
    const int64_t b = x.state.size(0);
    torch::Tensor f = encoder_->forward(images_.index_select(0, torch::cat({x.state, x.next})).to(device_));
    torch::Tensor logits = heads_->ClassifyWithNext(f.narrow(0, 0, b), f.narrow(0, b, b), x.prev.to(device_));
    correct += Accuracy(logits.cpu(), x.optimal).sum().item<double>();
  }
  if (dp_ && dp_->world() > 1) {
    torch::Tensor sum = torch::tensor({correct}, torch::kDouble);
    dp_->Sum(sum, "stage 1 validation");
    correct = sum.item<double>();
  }
  return correct / validation_.size();
}

void Trainer::StartFromRun(const fs::path& run, Progress& p) {
  LoadedRun from = LoadRun(run, device_);
  const fs::path file = run / kCheckpoint;
  Json meta = ReadCheckpointMeta(file);
  JsonField m(meta, file.string());
  MJNAV_CHECK(from.config.goal == "view", "--encoder " << run.string() << ": a label-goal run; give a NeoNav run of target views");
  MJNAV_CHECK(m["stage"].Int() >= 2, "--encoder " << run.string() << ": its stage 1 has not finished");
  MJNAV_CHECK(from.modality == opt_.modality,
              "--encoder " << run.string() << ": trained on " << from.modality << ", this run takes " << opt_.modality);
  for (const char* field : {"encoder", "in_channels", "image_size", "feature", "action_fc", "preset"})
    MJNAV_CHECK(from.config.ToJson()[field] == opt_.model.ToJson()[field],
                "--encoder " << run.string() << ": model config field " << field << ": " << from.config.ToJson()[field].dump()
                             << " there, " << opt_.model.ToJson()[field].dump() << " here");
  MJNAV_CHECK(from.config.classifier_layers == opt_.model.classifier_layers,
              "--encoder " << run.string() << ": model config field classifier_layers differs");
  torch::NoGradGuard no_grad;
  auto copy = [](torch::nn::Module& to, torch::nn::Module& source, const std::vector<std::string>& prefixes) {
    auto params = source.named_parameters(), buffers = source.named_buffers();
    auto wanted = [&](const std::string& name) {
      return prefixes.empty() || std::any_of(prefixes.begin(), prefixes.end(), [&](const std::string& x) { return name.rfind(x, 0) == 0; });
    };
    for (auto& t : to.named_parameters())
      if (wanted(t.key())) t.value().copy_(params[t.key()]);
    for (auto& t : to.named_buffers())
      if (wanted(t.key())) t.value().copy_(buffers[t.key()]);
  };
  copy(*encoder_, *from.encoder, {});
  copy(*heads_, *from.heads, {"c_action", "classifier"});
  p.stage = 2;
  p.epoch = 0;
  p.stage1_epochs = 0;
  p.stage1_accuracy = m["stage1_accuracy"].Number();
  if (leader()) std::printf("stage 1 from %s (validation accuracy %.3f there)\n", run.c_str(), p.stage1_accuracy);
}

void Trainer::StartFromTrained(const fs::path& run, Progress& p) {
  const fs::path file = run / kCheckpoint;
  MJNAV_CHECK(fs::exists(file), "--start-from " << run.string() << ": no checkpoint.pt (not a training run)");
  Json meta = ReadCheckpointMeta(file);
  JsonField m(meta, file.string());
  MJNAV_CHECK(m["stage"].Int(1, 3) >= 2, "--start-from " << run.string() << ": its stage 1 has not finished");
  ModelConfig from = ModelConfig::FromJson(m["model"]), mine = opt_.model;
  from.goal_checker = mine.goal_checker = 0;  // what this run may add
  from.act = mine.act = "argmax";
  const std::string diff = mine.FirstDifference(from);
  MJNAV_CHECK(diff.empty(), "--start-from " << run.string() << ": model config field " << diff);
  JsonField options = m["options"];
  const std::string modality = options.Has("modality") ? options["modality"].String() : "depth";
  MJNAV_CHECK(modality == opt_.modality,
              "--start-from " << run.string() << ": trained on " << modality << ", this run takes " << opt_.modality);
  LoadWeights(file, encoder_, heads_);
  p.stage = 2;
  p.epoch = m["epoch"].Int(0, kMaxEpochs);
  p.stage1_epochs = m["stage1_epochs"].Int(0, kMaxEpochs);
  p.stage1_accuracy = m["stage1_accuracy"].Number();
  if (leader())
    std::printf("stages 1 and 2 from %s (%d stage-2 epochs there)\n", run.c_str(), p.epoch);
}

void Trainer::TrainChecker() {
  GoalCheckerTraining t;
  t.steps = opt_.checker_steps;
  t.min_precision = opt_.checker_precision;
  checker_report_ = TrainGoalChecker(checker_, features_, checker_scenes_, calibration_, opt_.model.views, t, opt_.seed,
                                     leader());
  if (leader())
    std::printf("goal checker: %d steps (bce %.4f); threshold %.3f: precision %.3f, recall %.3f, AUC %.3f on %lld "
                "pairs of %s\n",
                t.steps, checker_report_.final_loss, checker_report_.threshold, checker_report_.precision,
                checker_report_.recall, checker_report_.auc, static_cast<long long>(checker_report_.calibration_pairs),
                calibration_source_.c_str());
  std::fflush(stdout);
}

Json Trainer::CheckerJson() const {
  const GoalCheckerReport& r = checker_report_;
  return {{"threshold", r.threshold}, {"precision", r.precision}, {"recall", r.recall}, {"auc", r.auc},
          {"calibration_pairs", r.calibration_pairs}, {"calibration", calibration_source_}, {"final_loss", r.final_loss}};
}

void Trainer::CacheFeatures() {
  encoder_->eval();
  features_ = EncodeAll(encoder_, images_, device_);
}

double Trainer::Stage2Epoch(torch::optim::Optimizer& optimizer, const Progress& p, Rng& rng, double* loss) {
  std::vector<int> order = train_;
  order.insert(order.end(), validation_.begin(), validation_.end());  // stage 2 uses every sample
  std::sort(order.begin(), order.end());
  Shuffle(order, rng);
  heads_->train();
  if (opt_.joint) encoder_->train();
  ProgressBar bar("stage 2 epoch " + std::to_string(p.epoch + 1), int64_t(order.size()), "samples", leader());
  double correct = 0, loss_sum = 0;
  int64_t step = int64_t(p.epoch) * int64_t((order.size() + opt_.batch - 1) / opt_.batch);
  const int64_t k = opt_.model.views;
  for (size_t begin = 0; begin < order.size(); begin += opt_.batch, ++step) {
    size_t end = std::min(order.size(), begin + size_t(opt_.batch));
    const RankRows mine = MyRows(MakeBatch(order, begin, end, rng));
    const BatchIndex& x = mine.x;
    const int64_t b = x.state.size(0);
    const std::string where = "stage 2 epoch " + std::to_string(p.epoch + 1) + " step " + std::to_string(step);
    torch::Tensor all = torch::cat({x.views.reshape({-1}), x.target, x.next});
    torch::Tensor f = opt_.joint ? encoder_->forward(images_.index_select(0, all).to(device_))
                                 : features_.index_select(0, all.to(device_));
    torch::Tensor views = f.narrow(0, 0, b * k).reshape({b, k, -1});
    torch::Tensor target = opt_.model.goal == "label" ? x.label.to(device_) : f.narrow(0, b * k, b);
    torch::Tensor next = f.narrow(0, b * k + b, b);
    // The reparameterisation's draws for the whole batch, so each rank's rows get the ones a
    // single process would give them (one rank: the very draws forward() would make).
    torch::Tensor noise;
    if (opt_.model.generate && dp_->world() > 1)
      noise = torch::randn({int64_t(end - begin), opt_.model.latent}, torch::TensorOptions().device(device_))
                  .narrow(0, mine.first, b);
    auto out = heads_->forward(views, target, x.prev.to(device_), x.action.to(device_), true, noise);
    torch::Tensor next_image;
    if (opt_.model.pixel_decoder) next_image = images_.index_select(0, x.next).to(device_);
    LossTerms t = NeoNavLoss(opt_.model, out, next.detach(), x.optimal.to(device_), next_image, opt_.stop_weight,
                             mine.share);
    const double acc = mine.rows > 0 ? Accuracy(out.logits.detach().cpu(), x.optimal).sum().item<double>() : 0.0;
    const StepValues v = Gather(t, acc, where);
    if (!std::isfinite(v.total)) FailNotFinite(p, step, v);
    optimizer.zero_grad();
    t.total.backward();
    SumGradients(optimizer, where);
    optimizer.step();
    if (opt_.joint) ShareBuffers(where);
    correct += v.correct;
    loss_sum += v.total * double(end - begin);
    Log(p, step, v, v.correct / double(end - begin));
    bar.Update(int64_t(end));
    char note[96];
    std::snprintf(note, sizeof note, "loss %.3f recon %.2f kl %.2f ce %.3f acc %.2f", v.total, v.recon, v.kl, v.ce,
                  correct / end);
    bar.SetNote(note);
  }
  bar.Finish();
  *loss = loss_sum / order.size();
  return correct / order.size();
}

void Trainer::Log(const Progress& p, int64_t step, const StepValues& v, double accuracy) {
  if (!leader()) return;
  char line[256];
  std::snprintf(line, sizeof line, "%d,%d,%lld,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f\n", p.stage, p.epoch + 1,
                static_cast<long long>(step), v.total, v.recon, v.kl, v.ce, v.pixel, accuracy);
  log_.Append(line);
}

void Trainer::TrimLog(const Progress& p, bool resumed) {
  // Keep the steps of the epochs the checkpoint holds.
  log_.Start(resumed, [&](const std::string& line) {
    int stage = 0, epoch = 0;
    if (std::sscanf(line.c_str(), "%d,%d", &stage, &epoch) != 2) return false;
    return stage < p.stage || (stage == p.stage && epoch <= p.epoch);
  });
}

void Trainer::FailNotFinite(const Progress& p, int64_t step, const StepValues& v) {
  MJNAV_FAIL("stage " << p.stage << " epoch " << p.epoch + 1 << " step " << step
                      << ": the loss is not finite (total " << v.total << ", recon " << v.recon << ", kl " << v.kl
                      << ", ce " << v.ce << "); training stopped, " << (run_ / kCheckpoint).string()
                      << " keeps the last good epoch");
}

void Trainer::SaveCheckpoint(const torch::optim::Optimizer& optimizer, const Progress& p) {
  if (dp_ && dp_->world() > 1) {
    std::vector<torch::Tensor> weights = encoder_->parameters();
    for (auto& t : heads_->parameters()) weights.push_back(t);
    dp_->KeepInStep(weights, "stage " + std::to_string(p.stage) + " epoch " + std::to_string(p.epoch));
  }
  if (!leader()) return;  // the other ranks hold the same weights
  Json meta = {{"format", kNeoNavCheckpointFormat}, {"model", opt_.model.ToJson()},
               {"options", opt_.ToJson()}, {"stage", p.stage}, {"epoch", p.epoch},
               {"stage1_epochs", p.stage1_epochs}, {"stage1_accuracy", p.stage1_accuracy},
               {"software_version", MJNAV_VERSION}};
  if (p.stage == 3) meta["goal_checker"] = CheckerJson();
  torch::serialize::OutputArchive archive, enc, heads, optim, checker;
  encoder_->save(enc);
  heads_->save(heads);
  if (checker_) {
    checker_->save(checker);
    archive.write("checker", checker);
  }
  SaveOptimizerState(optimizer, optim);
  archive.write("encoder", enc);
  archive.write("heads", heads);
  archive.write("optimizer", optim);
  archive.write("meta", c10::IValue(meta.dump()));
  log_.Flush();
  WriteArchiveFile(run_ / kCheckpoint, archive);
  WriteJsonFile(run_ / kRunJson, meta);
}

bool Trainer::LoadCheckpoint(torch::optim::Optimizer* optimizer, Progress& p) {
  const fs::path file = run_ / kCheckpoint;
  if (!fs::exists(file)) return false;
  Json meta = ReadCheckpointMeta(file);
  JsonField m(meta, file.string());
  ModelConfig saved = ModelConfig::FromJson(m["model"]);
  std::string diff = opt_.model.FirstDifference(saved);
  MJNAV_CHECK(diff.empty(), file.string() << ": model config field " << diff
                                          << " (the checkpoint was trained with another config)");
  // Everything but the epoch limits must match: raising a limit continues training longer.
  Json options = opt_.ToJson();
  options.erase("stage1_epochs");
  options.erase("stage2_epochs");
  for (auto it = options.begin(); it != options.end(); ++it)
    MJNAV_CHECK(meta["options"].contains(it.key()) && meta["options"][it.key()] == it.value(),
                file.string() << ": option " << it.key() << ": " << it.value().dump()
                              << " here, " << meta["options"].value(it.key(), Json()).dump()
                              << " in the checkpoint (--resume continues the same run)");
  CheckResumedWorldSize(meta["options"], opt_.ranks, file.string());
  p.stage = m["stage"].Int(1, checker_ ? 3 : 2);
  p.epoch = m["epoch"].Int(0, kMaxEpochs);
  p.stage1_epochs = m["stage1_epochs"].Int(0, kMaxEpochs);
  p.stage1_accuracy = m["stage1_accuracy"].Number();
  if (!(p.stage1_accuracy >= 0 && p.stage1_accuracy <= 1)) m["stage1_accuracy"].Fail("must be in [0, 1]");
  LoadWeights(file, encoder_, heads_, checker_ ? &checker_ : nullptr);
  if (p.stage == 3) {
    JsonField c = m["goal_checker"];
    checker_report_.threshold = c["threshold"].Number();
    checker_report_.precision = c["precision"].Number();
    checker_report_.recall = c["recall"].Number();
    checker_report_.auc = c["auc"].Number();
    checker_report_.calibration_pairs = c["calibration_pairs"].Int(0);
    checker_report_.final_loss = c["final_loss"].Number();
    calibration_source_ = c["calibration"].String();
  }
  if (optimizer) {
    torch::serialize::InputArchive archive, optim;
    archive.load_from(file.string());
    archive.read("optimizer", optim);
    LoadOptimizerState(*optimizer, optim);
  }
  return true;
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
  std::optional<OutputDir> out;
  if (leader()) {  // rank 0 alone writes the run folder
    out.emplace(run_, "--out");
    if (!opt_.resume) {
      std::error_code ec;
      fs::remove(run_ / kCheckpoint, ec);
      log_.Start(false, {});
    } else {
      if (resumed) std::printf("resuming from stage %d after epoch %d\n", p.stage, p.epoch);
      // Without a checkpoint nothing is kept: rows a killed first epoch logged go too.
      TrimLog(p, resumed);
    }
    out->Keep();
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

}  // namespace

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
  return Trainer(o, std::move(split)).Run();
}

}  // namespace mjnav::agent
