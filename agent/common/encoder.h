#pragma once
// The shared image encoder f(x) of every learned agent (DESIGN.md section 5): NeoNav trains it,
// the baselines take its frozen features. Torch lives in this header: only the agent's .cpp
// files and its tests include it.

#include <string>

#include <torch/torch.h>

namespace mjnav::agent {

/// ResNet-50 (Bottleneck 3-4-6-3, first conv taking the input channels, from scratch) when
/// `arch` is "resnet50", else a compact 4-conv network; [N, C, H, W] -> [N, feature].
class EncoderImpl : public torch::nn::Module {
 public:
  EncoderImpl(const std::string& arch, int in_channels, int feature);
  torch::Tensor forward(torch::Tensor images);

 private:
  torch::nn::Sequential body_{nullptr};
  torch::nn::Linear out_{nullptr};
};
TORCH_MODULE(Encoder);

/// f(x) of every image [N, C, H, W], encoded in batches without gradients, on `device`.
torch::Tensor EncodeAll(Encoder& encoder, const torch::Tensor& images, torch::Device device);

}  // namespace mjnav::agent
