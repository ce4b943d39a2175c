#include "agent/neonav/imagine.h"

#include "agent/common/checkpoint.h"
#include "agent/common/model_inputs.h"
#include "agent/common/training_samples.h"
#include "agent/neonav/neonav_run.h"
#include "core/error.h"
#include "dataset/native_format.h"

namespace mjnav::agent {

ImaginedView Imagine(const std::filesystem::path& run_dir, const std::filesystem::path& dataset_file,
                     int state, int target) {
  LoadedRun run = LoadRun(run_dir);
  const ModelConfig& config = run.config;
  MJNAV_CHECK(config.pixel_decoder, run_dir.string() << ": trained without --pixel-decoder, so the model "
                                                     << "imagines features only, not images");
  dataset::Dataset d = dataset::ReadDataset(dataset_file);
  MJNAV_CHECK(state >= 0 && state < d.num_states(), "--state " << state << ": out of range (" << d.num_states() << " states)");
  MJNAV_CHECK(target >= 0 && target < d.num_states(), "--target " << target << ": out of range (" << d.num_states() << " states)");
  torch::NoGradGuard no_grad;
  ImaginedView v;
  v.modality = run.modality;
  torch::Tensor images = ModelInputs(d, v.modality, dataset_file.string());
  CheckModelViews(d, config.views, dataset_file.string());
  std::vector<int> views = NodeViews(d, state, config.views);
  std::vector<int64_t> idx(views.begin(), views.end());
  idx.push_back(target);
  torch::Tensor f = run.encoder->forward(images.index_select(0, torch::tensor(idx, torch::kLong)));
  torch::Tensor prev = torch::zeros({1, 7});
  auto out = run.heads->forward(f.narrow(0, 0, config.views).unsqueeze(0), f.narrow(0, config.views, 1), prev, {}, false);
  v.action = int(out.logits.argmax(1).item<int64_t>());
  v.next_state = v.action < kNumMoves && d.next[state][v.action] >= 0 ? d.next[state][v.action] : state;
  v.channels = config.in_channels;
  v.width = v.height = config.image_size;
  auto flat = [](torch::Tensor t) {
    t = t.clamp(0, 1).contiguous();
    return std::vector<float>(t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
  };
  v.current = flat(images[state]);
  v.imagined = flat(out.image[0]);
  v.real = flat(images[v.next_state]);
  return v;
}

}  // namespace mjnav::agent
