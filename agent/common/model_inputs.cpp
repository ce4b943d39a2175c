#include "agent/common/model_inputs.h"

#include <algorithm>
#include <map>

#include "agent/neonav/model_config.h"
#include "benchmark/task_sampler.h"
#include "core/error.h"

namespace mjnav::agent {

torch::Tensor ModelInputs(const dataset::Dataset& d, const std::string& modality, const std::string& where) {
  const int channels = ChannelsOf(modality);
  const bool rgb = modality != "depth", depth = modality != "rgb";
  MJNAV_CHECK(d.views.count == d.num_states(), where << ": holds no views; training needs rendered images");
  MJNAV_CHECK(!rgb || d.modalities.rgb, where << ": has no rgb views; --modality " << modality << " needs them");
  MJNAV_CHECK(!depth || d.modalities.depth, where << ": has no depth views; --modality " << modality << " needs them");
  const int64_t s = d.num_states(), h = d.height, w = d.width;
  torch::Tensor out = torch::empty({s, channels, h, w});
  if (rgb) {
    torch::Tensor t = torch::from_blob(const_cast<uint8_t*>(d.views.rgb.data()), {s, h, w, 3}, torch::kUInt8);
    out.narrow(1, 0, 3).copy_(t.permute({0, 3, 1, 2}).to(torch::kFloat) / 255.0);
  }
  if (depth) {
    torch::Tensor z = torch::from_blob(const_cast<float*>(d.views.depth.data()), {s, 1, h, w}, torch::kFloat);
    const int64_t first = rgb ? 3 : 0;
    out.narrow(1, first, 1).copy_((z / kDepthRange).clamp(0, 1));
    out.narrow(1, first + 1, 1).copy_((z > 0).to(torch::kFloat));
  }
  return out;
}

int ImageFeatureChannels(const std::string& modality) {
  if (modality == "semantic") return int(benchmark::SemanticCategories().size()) + 1;
  MJNAV_CHECK(modality == "depth" || modality == "rgb" || modality == "rgbd",
              "--modality: '" << modality << "' (TD-Semantic takes semantic, depth, rgb or rgbd)");
  return ChannelsOf(modality);
}

torch::Tensor ImageFeatureInputs(const dataset::Dataset& d, const std::string& modality, const std::string& where) {
  const int64_t channels = ImageFeatureChannels(modality);
  if (modality != "semantic") return ModelInputs(d, modality, where);
  MJNAV_CHECK(d.views.count == d.num_states() && d.modalities.semantic,
              where << ": has no segmentation views; --modality semantic needs them (render with semantic)");
  // Channel of every object id: its category's, or the last one for any other object.
  const auto& categories = benchmark::SemanticCategories();
  std::map<int, int64_t> channel_of;
  for (const auto& [id, category] : d.ObjectCategories()) {
    auto it = std::find(categories.begin(), categories.end(), category);
    channel_of[id] = it == categories.end() ? channels - 1 : int64_t(it - categories.begin());
  }
  const int64_t s = d.num_states(), pixels = int64_t(d.height) * d.width;
  torch::Tensor out = torch::zeros({s, channels, d.height, d.width});
  float* o = out.data_ptr<float>();
  const int32_t* ids = d.views.semantic.data();
  for (int64_t v = 0; v < s; ++v)
    for (int64_t p = 0; p < pixels; ++p) {
      const int32_t id = ids[v * pixels + p];
      if (id < 0) continue;  // structure or nothing
      auto it = channel_of.find(id);
      o[(v * channels + (it == channel_of.end() ? channels - 1 : it->second)) * pixels + p] = 1;
    }
  return out;
}

}  // namespace mjnav::agent
