#include "agent/neonav/neonav_policy.h"

#include "agent/common/checkpoint.h"
#include "agent/common/device.h"
#include "agent/common/model_inputs.h"
#include "agent/common/training_samples.h"
#include "agent/neonav/neonav_run.h"
#include "core/error.h"
#include "dataset/native_format.h"

namespace mjnav::agent {

namespace {

class NeoNavPolicy : public benchmark::Policy {
 public:
  NeoNavPolicy(const std::filesystem::path& run_dir, const std::vector<std::filesystem::path>& files,
               const std::string& device)
      : device_(DeviceNamed(device)), name_() {
    LoadedRun run = LoadRun(run_dir, device_);
    config_ = run.config;
    name_ = config_.AgentName();
    heads_ = run.heads;
    checker_ = run.checker;
    threshold_ = run.checker_threshold;
    for (const auto& f : files) {
      dataset::Dataset d = dataset::ReadDataset(f);
      CheckModelViews(d, config_.views, f.string());
      features_.push_back(EncodeAll(run.encoder, ModelInputs(d, run.modality, f.string()), device_));
      std::vector<std::vector<int>> views(d.num_states());
      for (int s = 0; s < d.num_states(); ++s) views[s] = NodeViews(d, s, config_.views);
      views_.push_back(std::move(views));
    }
  }

  std::string name() const override { return name_; }
  bool semantic_goals() const override { return config_.goal == "label"; }
  bool view_goals() const override { return config_.goal == "view"; }
  bool stochastic() const override { return config_.act == "sample"; }

  std::vector<benchmark::ActionProbabilities> Act(const std::vector<benchmark::PolicyQuery>& queries) override {
    return Decide(queries, nullptr);
  }

  std::vector<float> StopScores(const std::vector<benchmark::PolicyQuery>& queries) override {
    if (!checker_) return Policy::StopScores(queries);
    std::vector<float> scores;
    Decide(queries, &scores);
    return scores;
  }

 private:
  /// The action probabilities; with a goal checker, stop is its decision: all of the
  /// probability where it says "arrived", none elsewhere (the moves keep their proportions).
  /// `checker_scores`, when given, receives the checker's probabilities.
  std::vector<benchmark::ActionProbabilities> Decide(const std::vector<benchmark::PolicyQuery>& queries,
                                                     std::vector<float>* checker_scores) {
    torch::NoGradGuard no_grad;
    const int64_t b = int64_t(queries.size()), k = config_.views;
    std::vector<benchmark::ActionProbabilities> out(b);
    if (b == 0) return out;
    const bool labels = config_.goal == "label";
    for (const auto& q : queries) {
      MJNAV_CHECK(labels || q.goal_label < 0,
                  name_ << ": semantic goals need a model trained on label goals; this one takes target views");
      MJNAV_CHECK(!labels || (q.goal_label >= 0 && q.goal_label < config_.labels),
                  name_ << ": takes a category label as the goal (the semantic suite), not a target view");
    }
    std::vector<float> goal_labels(size_t(labels ? b * config_.labels : 0), 0.f);
    std::vector<torch::Tensor> views, targets;
    std::vector<float> prev(b * 7, 0.f);
    for (int64_t i = 0; i < b; ++i) {
      const auto& q = queries[i];
      MJNAV_CHECK(q.scene >= 0 && q.scene < int(features_.size()), "policy: scene " << q.scene << " out of range");
      const torch::Tensor& f = features_[q.scene];
      std::vector<int64_t> idx(views_[q.scene][q.state].begin(), views_[q.scene][q.state].end());
      views.push_back(f.index_select(0, torch::tensor(idx, torch::kLong).to(device_)));
      if (labels)
        goal_labels[size_t(i * config_.labels + q.goal_label)] = 1;
      else
        targets.push_back(f[q.target]);
      if (q.prev_action >= 0) prev[i * 7 + q.prev_action] = 1;
    }
    torch::Tensor goal = labels ? torch::from_blob(goal_labels.data(), {b, config_.labels}).clone().to(device_)
                                : torch::stack(targets);
    torch::Tensor at = torch::stack(views).reshape({b, k, -1});
    torch::Tensor p = heads_->Act(at, goal, torch::from_blob(prev.data(), {b, 7}).clone().to(device_))
                          .to(torch::kCPU).contiguous();
    const float* data = p.data_ptr<float>();
    for (int64_t i = 0; i < b; ++i) std::copy(data + 7 * i, data + 7 * i + 7, out[i].begin());
    if (!checker_) return out;
    torch::Tensor arrived = torch::sigmoid(checker_->forward(at, goal)).to(torch::kCPU).contiguous();
    const float* c = arrived.data_ptr<float>();
    for (int64_t i = 0; i < b; ++i) {
      if (checker_scores) checker_scores->push_back(c[i]);
      benchmark::ActionProbabilities& a = out[i];
      if (c[i] >= threshold_) {
        a.fill(0.f);
        a[kStop] = 1.f;
        continue;
      }
      a[kStop] = 0.f;
      float sum = 0.f;
      for (int m = 0; m < kNumMoves; ++m) sum += a[m];
      for (int m = 0; m < kNumMoves; ++m) a[m] = sum > 0.f ? a[m] / sum : 1.f / kNumMoves;
    }
    return out;
  }

  torch::Device device_;
  std::string name_;
  ModelConfig config_;
  NeoNavHeads heads_{nullptr};
  GoalChecker checker_{nullptr};  // decides stop when the run has one
  double threshold_ = 0.5;
  std::vector<torch::Tensor> features_;              // per scene: [S, F]
  std::vector<std::vector<std::vector<int>>> views_; // per scene, per state: K states
};

}  // namespace

std::unique_ptr<benchmark::Policy> LoadNeoNavPolicy(const std::filesystem::path& run_dir,
                                                    const std::vector<std::filesystem::path>& files,
                                                    const std::string& device) {
  return std::make_unique<NeoNavPolicy>(run_dir, files, device);
}

}  // namespace mjnav::agent
