#pragma once
// The device a learned agent trains or acts on, as --device names it (the build's LibTorch
// decides whether cuda exists: a CUDA build via Torch_DIR).

#include <string>

#include <torch/torch.h>

namespace mjnav::agent {

/// "cuda" -> the first CUDA device, anything else -> the CPU (the options' Validate() has
/// refused other names).
torch::Device DeviceNamed(const std::string& name);

/// Fails "--device cuda: no CUDA device ..." when `name` is cuda and this LibTorch has none.
void CheckDeviceAvailable(const std::string& name);

}  // namespace mjnav::agent
