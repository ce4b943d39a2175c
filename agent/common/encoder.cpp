#include "agent/common/encoder.h"

#include <algorithm>
#include <vector>

namespace mjnav::agent {

namespace nn = torch::nn;

namespace {

// ResNet's bottleneck: 1x1 -> 3x3 (stride) -> 1x1 (x4), with a projection when shapes change.
class BottleneckImpl : public nn::Module {
 public:
  BottleneckImpl(int in, int width, int stride) {
    const int out = 4 * width;
    main_ = register_module("main", nn::Sequential(
        nn::Conv2d(nn::Conv2dOptions(in, width, 1).bias(false)), nn::BatchNorm2d(width), nn::ReLU(),
        nn::Conv2d(nn::Conv2dOptions(width, width, 3).stride(stride).padding(1).bias(false)),
        nn::BatchNorm2d(width), nn::ReLU(),
        nn::Conv2d(nn::Conv2dOptions(width, out, 1).bias(false)), nn::BatchNorm2d(out)));
    if (stride != 1 || in != out)
      shortcut_ = register_module("shortcut", nn::Sequential(
          nn::Conv2d(nn::Conv2dOptions(in, out, 1).stride(stride).bias(false)), nn::BatchNorm2d(out)));
  }
  torch::Tensor forward(torch::Tensor x) {
    torch::Tensor skip = shortcut_ ? shortcut_->forward(x) : x;
    return torch::relu(main_->forward(x) + skip);
  }

 private:
  nn::Sequential main_{nullptr}, shortcut_{nullptr};
};
TORCH_MODULE(Bottleneck);

nn::Sequential ResNet50(int channels) {
  nn::Sequential s(nn::Conv2d(nn::Conv2dOptions(channels, 64, 7).stride(2).padding(3).bias(false)),
                   nn::BatchNorm2d(64), nn::ReLU(),
                   nn::MaxPool2d(nn::MaxPool2dOptions(3).stride(2).padding(1)));
  int in = 64;
  const int blocks[4] = {3, 4, 6, 3}, widths[4] = {64, 128, 256, 512};
  for (int stage = 0; stage < 4; ++stage)
    for (int b = 0; b < blocks[stage]; ++b) {
      s->push_back(Bottleneck(in, widths[stage], b == 0 && stage > 0 ? 2 : 1));
      in = 4 * widths[stage];
    }
  s->push_back(nn::AdaptiveAvgPool2d(nn::AdaptiveAvgPool2dOptions(1)));
  s->push_back(nn::Flatten());
  return s;  // 2048 wide
}

nn::Sequential Compact(int channels) {
  nn::Sequential s;
  int in = channels;
  for (int out : {32, 64, 128, 256}) {
    s->push_back(nn::Conv2d(nn::Conv2dOptions(in, out, out == 32 ? 5 : 3).stride(2).padding(out == 32 ? 2 : 1)));
    s->push_back(nn::BatchNorm2d(out));
    s->push_back(nn::ReLU());
    in = out;
  }
  s->push_back(nn::AdaptiveAvgPool2d(nn::AdaptiveAvgPool2dOptions(1)));
  s->push_back(nn::Flatten());
  return s;  // 256 wide
}

}  // namespace

EncoderImpl::EncoderImpl(const std::string& arch, int in_channels, int feature) {
  const bool resnet = arch == "resnet50";
  body_ = register_module("body", resnet ? ResNet50(in_channels) : Compact(in_channels));
  out_ = register_module("out", nn::Linear(resnet ? 2048 : 256, feature));
}

torch::Tensor EncoderImpl::forward(torch::Tensor images) { return torch::relu(out_->forward(body_->forward(images))); }

torch::Tensor EncodeAll(Encoder& encoder, const torch::Tensor& images, torch::Device device) {
  constexpr int64_t kBatch = 256;
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> parts;
  for (int64_t begin = 0; begin < images.size(0); begin += kBatch)
    parts.push_back(encoder->forward(images.narrow(0, begin, std::min(kBatch, images.size(0) - begin)).to(device)));
  return torch::cat(parts, 0);
}

}  // namespace mjnav::agent
