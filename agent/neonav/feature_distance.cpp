#include "agent/neonav/feature_distance.h"

#include "agent/common/checkpoint.h"
#include "agent/common/model_inputs.h"
#include "agent/neonav/neonav_run.h"
#include "core/error.h"
#include "dataset/native_format.h"

namespace mjnav::agent {

namespace {

class FeatureDistanceScorer : public benchmark::Policy {
 public:
  FeatureDistanceScorer(const std::filesystem::path& run_dir, const std::vector<std::filesystem::path>& files) {
    LoadedRun run = LoadRun(run_dir);
    for (const auto& f : files)
      features_.push_back(EncodeAll(run.encoder, ModelInputs(dataset::ReadDataset(f), run.modality, f.string()), torch::kCPU));
  }

  std::string name() const override { return "feature distance (training-free)"; }

  std::vector<benchmark::ActionProbabilities> Act(const std::vector<benchmark::PolicyQuery>& queries) override {
    benchmark::ActionProbabilities moves{};
    for (int m = 0; m < kNumMoves; ++m) moves[m] = 1.f / kNumMoves;
    return std::vector<benchmark::ActionProbabilities>(queries.size(), moves);
  }

  std::vector<float> StopScores(const std::vector<benchmark::PolicyQuery>& queries) override {
    torch::NoGradGuard no_grad;
    std::vector<float> scores;
    for (const auto& q : queries) {
      MJNAV_CHECK(q.scene >= 0 && q.scene < int(features_.size()), "feature distance: scene " << q.scene << " out of range");
      const torch::Tensor& f = features_[size_t(q.scene)];
      scores.push_back(-(f[q.state] - f[q.target]).norm().item<float>());
    }
    return scores;
  }

 private:
  std::vector<torch::Tensor> features_;  // per scene: [S, F]
};

}  // namespace

std::unique_ptr<benchmark::Policy> LoadFeatureDistanceScorer(const std::filesystem::path& run_dir,
                                                             const std::vector<std::filesystem::path>& files) {
  return std::make_unique<FeatureDistanceScorer>(run_dir, files);
}

}  // namespace mjnav::agent
