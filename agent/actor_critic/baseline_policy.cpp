#include "agent/actor_critic/baseline_policy.h"

#include <algorithm>
#include <map>

#include "agent/actor_critic/baseline_run.h"
#include "agent/common/checkpoint.h"
#include "agent/common/device.h"
#include "agent/common/model_inputs.h"
#include "agent/common/training_samples.h"
#include "benchmark/task_sampler.h"
#include "core/error.h"
#include "dataset/native_format.h"

namespace mjnav::agent {

namespace {

class BaselinePolicy : public benchmark::Policy {
 public:
  BaselinePolicy(const std::filesystem::path& run_dir, const std::vector<std::filesystem::path>& files,
                 const std::string& expected, const std::string& device)
      : device_(DeviceNamed(device)) {
    const std::filesystem::path file = BaselinePolicyFile(run_dir);
    const std::string agent = CheckpointAgent(file);
    MJNAV_CHECK(expected.empty() || agent == expected,
                run_dir.string() << ": a run of " << agent << ", not of " << expected << " (--agent " << agent << ":RUN)");
    BaselineRun run = LoadBaselineCheckpoint(file, device_);
    config_ = run.config;
    takes_images_ = config_.TakesImages();
    net_ = run.net;
    name_ = config_.AgentName();
    std::vector<torch::Tensor> features;
    int64_t rows = 0;
    for (const auto& f : files) {
      dataset::Dataset d = dataset::ReadDataset(f);
      CheckModelViews(d, config_.views, f.string());
      if (takes_images_) {
        torch::Tensor x = ImageFeatureInputs(d, run.modality, f.string());
        MJNAV_CHECK(x.size(1) * x.size(2) * x.size(3) == config_.feature,
                    f.string() << ": images are " << x.size(3) << "x" << x.size(2) << ", " << name_ << " takes "
                               << config_.feature / config_.in_channels << " pixels");
        // Its convolutions once per state (the weights are fixed here), in slices.
        torch::NoGradGuard no_grad;
        std::vector<torch::Tensor> embedded;
        for (int64_t i = 0; i < x.size(0); i += 256)
          embedded.push_back(net_->EmbedViews(x.narrow(0, i, std::min<int64_t>(256, x.size(0) - i)).flatten(1).to(device_)));
        features.push_back(torch::cat(embedded, 0));
      } else {
        features.push_back(EncodeAll(run.encoder, ModelInputs(d, run.modality, f.string()), device_));
      }
      offset_.push_back(rows);
      views_.push_back(AllNodeViews(d, config_.views, rows));
      rows += d.num_states();
      auto head = std::find(config_.scenes.begin(), config_.scenes.end(), d.scene);
      head_.push_back(head == config_.scenes.end() ? int64_t(config_.scenes.size()) : int64_t(head - config_.scenes.begin()));
    }
    if (!features.empty()) features_ = torch::cat(features, 0);
  }

  std::string name() const override { return name_; }
  // A3C acts by sampling its policy (what it was trained to do, with an entropy bonus);
  // TD-Semantic takes the action of the highest value.
  bool stochastic() const override { return !takes_images_; }
  bool semantic_goals() const override { return takes_images_; }
  bool view_goals() const override { return !takes_images_; }

  std::vector<benchmark::ActionProbabilities> Act(const std::vector<benchmark::PolicyQuery>& queries) override {
    torch::NoGradGuard no_grad;
    const int64_t b = int64_t(queries.size()), k = config_.views, m = net_->memory_size();
    std::vector<benchmark::ActionProbabilities> out(static_cast<size_t>(b));
    if (b == 0) return out;
    const int64_t labels = int64_t(benchmark::SemanticCategories().size());
    std::vector<torch::Tensor> memory;
    std::vector<int64_t> view_rows, target_rows;  // rows of features_
    std::vector<float> one_hot(size_t(takes_images_ ? b * labels : 0), 0.f);
    std::vector<float> prev(size_t(b * 7), 0.f);
    std::vector<int64_t> heads;
    for (int64_t i = 0; i < b; ++i) {
      const auto& q = queries[size_t(i)];
      if (takes_images_) {
        MJNAV_CHECK(q.goal_label >= 0 && q.goal_label < labels,
                    name_ << ": takes a category label as the goal, not a target view");
        one_hot[size_t(i * labels + q.goal_label)] = 1;
      } else {
        MJNAV_CHECK(q.goal_label < 0, name_ << ": semantic goals need an agent trained on label goals; this one takes target views");
      }
      MJNAV_CHECK(q.scene >= 0 && q.scene < int(views_.size()), "policy: scene " << q.scene << " out of range");
      const auto& nv = views_[size_t(q.scene)];
      view_rows.insert(view_rows.end(), nv.begin() + q.state * k, nv.begin() + (q.state + 1) * k);
      if (!takes_images_) target_rows.push_back(offset_[size_t(q.scene)] + q.target);
      if (q.prev_action >= 0) prev[size_t(i * 7 + q.prev_action)] = 1;
      heads.push_back(head_[size_t(q.scene)]);
      auto it = memory_.find(q.episode);
      memory.push_back(q.step > 0 && it != memory_.end() ? it->second : torch::zeros({m}, features_.options()));
    }
    AgentStep in;
    in.views = features_.index_select(0, torch::tensor(view_rows, torch::kLong).to(device_)).reshape({b, k, -1});
    in.target = takes_images_ ? torch::from_blob(one_hot.data(), {b, labels}).clone().to(device_)
                                      : features_.index_select(0, torch::tensor(target_rows, torch::kLong).to(device_));
    in.prev = torch::from_blob(prev.data(), {b, 7}).clone().to(device_);
    in.head = torch::tensor(heads, torch::kLong);
    in.embedded = takes_images_;
    AgentOutput o = net_->Step(in, torch::stack(memory));
    // Every call holds every episode still running (policy.h): the others' memory goes.
    std::map<int, torch::Tensor> kept;
    for (int64_t i = 0; i < b; ++i) kept[queries[size_t(i)].episode] = o.memory[i];
    memory_.swap(kept);
    torch::Tensor p = torch::softmax(o.logits, 1).to(torch::kCPU).contiguous();
    const float* data = p.data_ptr<float>();
    for (int64_t i = 0; i < b; ++i) std::copy(data + 7 * i, data + 7 * i + 7, out[size_t(i)].begin());
    return out;
  }

 private:
  torch::Device device_;
  std::string name_;
  BaselineConfig config_;
  bool takes_images_ = false;  ///< TD-Semantic: label goals, its own images (the registry's, looked up once)
  std::shared_ptr<ActorCriticNet> net_;
  torch::Tensor features_;                    // every scene's states, one after another: [sum S, F]
  std::vector<int64_t> offset_;               // per scene: its first row
  std::vector<std::vector<int64_t>> views_;   // per scene: K rows of features_ per state
  std::vector<int64_t> head_;                 // per scene
  std::map<int, torch::Tensor> memory_;       // per episode: [M]
};

}  // namespace

std::unique_ptr<benchmark::Policy> LoadBaselinePolicy(const std::filesystem::path& run_dir,
                                                      const std::vector<std::filesystem::path>& files,
                                                      const std::string& expected_agent, const std::string& device) {
  return std::make_unique<BaselinePolicy>(run_dir, files, expected_agent, device);
}

}  // namespace mjnav::agent
