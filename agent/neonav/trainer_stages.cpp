// NeoNav training: the epochs of stage 1 and 2, the goal checker's stage 3, batches and their
// ranks' rows (agent/neonav/neonav_trainer.h).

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

namespace mjnav::agent::neonav {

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
  folder_.log().Append(line);
}

void Trainer::FailNotFinite(const Progress& p, int64_t step, const StepValues& v) {
  MJNAV_FAIL("stage " << p.stage << " epoch " << p.epoch + 1 << " step " << step
                      << ": the loss is not finite (total " << v.total << ", recon " << v.recon << ", kl " << v.kl
                      << ", ce " << v.ce << "); training stopped, " << folder_.checkpoint().string()
                      << " keeps the last good epoch");
}

}  // namespace mjnav::agent::neonav
