#include "agent/neonav/goal_checker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "agent/common/training_samples.h"
#include "benchmark/scene_graph.h"
#include "benchmark/stop_probe.h"
#include "core/error.h"
#include "core/progress.h"

namespace mjnav::agent {

namespace nn = torch::nn;

GoalCheckerImpl::GoalCheckerImpl(int feature, int views, int hidden) {
  compare_ = register_module("compare", nn::Linear(2 * feature, hidden));
  body_ = register_module("body", nn::Linear(views * hidden, hidden));
  out_ = register_module("out", nn::Linear(hidden, 1));
}

torch::Tensor GoalCheckerImpl::forward(torch::Tensor views, torch::Tensor target) {
  const int64_t b = views.size(0);
  // Unit-length features: the comparison does not depend on how bright a view's features are.
  torch::Tensor v = torch::nn::functional::normalize(views, torch::nn::functional::NormalizeFuncOptions().dim(2));
  torch::Tensor g = torch::nn::functional::normalize(target, torch::nn::functional::NormalizeFuncOptions().dim(1))
                        .unsqueeze(1)
                        .expand_as(v);
  const double scale = std::sqrt(double(views.size(2)));  // entries of order 1
  torch::Tensor pair = torch::cat({(v - g).abs() * scale, v * g * double(views.size(2))}, 2);  // [B, K, 2F]
  torch::Tensor h = torch::relu(compare_->forward(pair)).reshape({b, -1});
  return out_->forward(torch::relu(body_->forward(h))).squeeze(1);
}

GoalCheckerScene MakeGoalCheckerScene(const dataset::Dataset& data, int k, int64_t offset, const benchmark::GoalRegion& rule,
                                      double near_m) {
  GoalCheckerScene s;
  s.offset = offset;
  s.states = data.num_states();
  s.views = AllNodeViews(data, k, offset);
  s.in_region.resize(size_t(s.states));
  s.near.resize(size_t(s.states));
  s.looking_alike.resize(size_t(s.states));
  for (int t = 0; t < data.num_states(); ++t) {
    const Eigen::Vector2d at = data.position[t].head<2>();
    for (int x = 0; x < data.num_states(); ++x) {
      if (rule.Contains(data, x, t))
        s.in_region[size_t(t)].push_back(offset + x);
      else if ((data.position[x].head<2>() - at).norm() <= near_m)
        (benchmark::InGoalRegion(data, x, t, near_m, rule.angle_deg, rule.heading) ? s.looking_alike : s.near)[size_t(t)].push_back(offset + x);
    }
  }
  return s;
}

void AppendNaturalPairs(const dataset::Dataset& data, int k, int64_t offset, const benchmark::GoalRegion& rule, int targets,
                        int max_actions, Rng& rng, LabelledPairs& out) {
  std::vector<int> all(size_t(data.num_states()));
  for (int i = 0; i < data.num_states(); ++i) all[size_t(i)] = i;
  Shuffle(all, rng);
  all.resize(std::min(all.size(), size_t(std::max(targets, 0))));
  std::sort(all.begin(), all.end());
  for (int t : all) {
    const std::vector<int> steps = benchmark::ActionsTo(data, t);
    for (int x = 0; x < data.num_states(); ++x) {
      if (steps[x] < 0 || steps[x] > max_actions) continue;
      for (int v : NodeViews(data, x, k)) out.views.push_back(offset + v);
      out.target.push_back(offset + t);
      out.in_region.push_back(rule.Contains(data, x, t));
    }
  }
}

torch::Tensor GoalCheckerProbabilities(GoalChecker& checker, const torch::Tensor& features,
                                       const torch::Tensor& state_views, const torch::Tensor& targets) {
  torch::NoGradGuard no_grad;
  constexpr int64_t kBatch = 4096;
  const int64_t n = state_views.size(0), k = state_views.size(1);
  std::vector<torch::Tensor> parts;
  const torch::Device device = features.device();
  for (int64_t begin = 0; begin < n; begin += kBatch) {
    const int64_t m = std::min(kBatch, n - begin);
    torch::Tensor v = features.index_select(0, state_views.narrow(0, begin, m).reshape({-1}).to(device)).reshape({m, k, -1});
    torch::Tensor g = features.index_select(0, targets.narrow(0, begin, m).to(device));
    parts.push_back(torch::sigmoid(checker->forward(v, g)).cpu());
  }
  return parts.empty() ? torch::zeros({0}) : torch::cat(parts);
}

namespace {

int64_t Pick(const std::vector<int64_t>& from, Rng& rng) { return from[size_t(UniformInt(rng, int(from.size())))]; }

/// The threshold with the highest recall at a precision of at least `min_precision` over the
/// calibration pairs (none reaches it, or 0: the highest F1), and its precision and recall.
void Calibrate(const std::vector<float>& p, const std::vector<uint8_t>& label, double min_precision,
               GoalCheckerReport& r) {
  std::vector<size_t> order(p.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p[a] > p[b]; });
  int64_t positives = 0;
  for (uint8_t l : label) positives += l;
  r.calibration_pairs = int64_t(p.size());
  if (positives == 0) return;  // keep 0.5
  double best = -1;
  bool reached = false;
  int64_t tp = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    tp += label[order[i]];
    if (i + 1 < order.size() && p[order[i + 1]] == p[order[i]]) continue;  // a threshold takes all ties
    const double precision = double(tp) / double(i + 1), recall = double(tp) / double(positives);
    const double f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0;
    // Scanning down the scores recall only grows: the last threshold with the precision wins.
    const bool enough = min_precision > 0 && precision >= min_precision;
    if (enough || (!reached && f1 > best)) {
      reached = reached || enough;
      best = f1;
      r.threshold = p[order[i]];
      r.precision = precision;
      r.recall = recall;
    }
  }
}

}  // namespace

GoalCheckerReport TrainGoalChecker(GoalChecker& checker, const torch::Tensor& features,
                                   const std::vector<GoalCheckerScene>& scenes, const LabelledPairs& calibration,
                                   int k, const GoalCheckerTraining& o, uint64_t seed, bool progress) {
  MJNAV_CHECK(!scenes.empty(), "goal checker: no training scenes");
  MJNAV_CHECK(o.steps >= 1 && o.batch >= 2 && std::isfinite(o.lr) && o.lr > 0, "goal checker: bad training options");
  const torch::Device device = features.device();
  Rng rng = ChildRng(seed, 313131);
  torch::manual_seed(seed * 7919 + 3000);
  torch::optim::Adam optimizer(checker->parameters(), torch::optim::AdamOptions(o.lr));
  checker->train();
  ProgressBar bar("goal checker", o.steps, "steps", progress);
  GoalCheckerReport report;
  double loss_sum = 0;
  int64_t loss_n = 0;
  std::vector<int64_t> views(size_t(o.batch) * size_t(k)), target(size_t(o.batch));
  std::vector<float> label(size_t(o.batch));
  for (int step = 0; step < o.steps; ++step) {
    for (int i = 0; i < o.batch; ++i) {
      const GoalCheckerScene& s = scenes[size_t(UniformInt(rng, int(scenes.size())))];
      const int t = UniformInt(rng, int(s.states));
      const auto& inside = s.in_region[size_t(t)];
      const auto& near = s.near[size_t(t)];
      const auto& alike = s.looking_alike[size_t(t)];
      const double u = Uniform01(rng);
      int64_t x;
      // A scene whose every state is in this target's region has only positives to give.
      if (u < 0.5 || inside.size() == size_t(s.states)) {
        x = Pick(inside, rng);  // never empty: the target is in its own region
        label[size_t(i)] = 1;
      } else if (u < 0.5 + o.alike_share && !alike.empty()) {
        x = Pick(alike, rng);
        label[size_t(i)] = 0;
      } else if (u < 0.5 + o.alike_share + o.near_share && !near.empty()) {
        x = Pick(near, rng);
        label[size_t(i)] = 0;
      } else {
        do x = s.offset + UniformInt(rng, int(s.states));
        while (std::binary_search(inside.begin(), inside.end(), x));
        label[size_t(i)] = 0;
      }
      target[size_t(i)] = s.offset + t;
      for (int v = 0; v < k; ++v) views[size_t(i) * k + v] = s.views[size_t(x - s.offset) * k + v];
    }
    const int64_t b = o.batch;
    torch::Tensor vi = torch::from_blob(views.data(), {b * k}, torch::kLong).to(device);
    torch::Tensor ti = torch::from_blob(target.data(), {b}, torch::kLong).to(device);
    torch::Tensor y = torch::from_blob(label.data(), {b}, torch::kFloat).clone().to(device);
    torch::Tensor logits = checker->forward(features.index_select(0, vi).reshape({b, k, -1}), features.index_select(0, ti));
    torch::Tensor loss = torch::binary_cross_entropy_with_logits(logits, y);
    optimizer.zero_grad();
    loss.backward();
    optimizer.step();
    const double l = loss.item<double>();
    MJNAV_CHECK(std::isfinite(l), "goal checker step " << step << ": the loss is not finite");
    loss_sum += l;
    ++loss_n;
    if ((step + 1) % 100 == 0 || step + 1 == o.steps) {
      report.final_loss = loss_sum / double(loss_n);
      char note[48];
      std::snprintf(note, sizeof note, "bce %.3f", report.final_loss);
      bar.SetNote(note);
      loss_sum = 0;
      loss_n = 0;
    }
    bar.Update(step + 1);
  }
  bar.Finish();
  checker->eval();
  const int64_t n = int64_t(calibration.target.size());
  if (n == 0) return report;
  std::vector<int64_t> cv = calibration.views, ct = calibration.target;
  torch::Tensor p = GoalCheckerProbabilities(checker, features, torch::from_blob(cv.data(), {n, k}, torch::kLong),
                                             torch::from_blob(ct.data(), {n}, torch::kLong));
  std::vector<float> probabilities(p.data_ptr<float>(), p.data_ptr<float>() + n);
  Calibrate(probabilities, calibration.in_region, o.min_precision, report);
  report.auc = benchmark::RocAuc(probabilities, calibration.in_region);
  return report;
}

}  // namespace mjnav::agent
