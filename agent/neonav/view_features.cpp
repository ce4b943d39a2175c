#include "agent/neonav/view_features.h"

#include "agent/common/checkpoint.h"
#include "agent/common/model_inputs.h"
#include "agent/neonav/neonav_run.h"
#include "core/error.h"

namespace mjnav::agent {

ViewFeatures EncodeViews(const std::filesystem::path& run_dir, const dataset::Dataset& data, const std::string& where) {
  LoadedRun run = LoadRun(run_dir);
  torch::Tensor images = ModelInputs(data, run.modality, where);
  MJNAV_CHECK(images.size(2) == run.config.image_size && images.size(3) == run.config.image_size,
              where << ": views are " << images.size(3) << "x" << images.size(2) << ", the encoder of "
                    << run_dir.string() << " takes " << run.config.image_size);
  torch::NoGradGuard no_grad;
  torch::Tensor f = EncodeAll(run.encoder, images, torch::kCPU).to(torch::kFloat).contiguous();
  ViewFeatures out;
  out.dim = int(f.size(1));
  out.values.assign(f.data_ptr<float>(), f.data_ptr<float>() + f.numel());
  return out;
}

}  // namespace mjnav::agent
