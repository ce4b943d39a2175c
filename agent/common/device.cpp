#include "agent/common/device.h"

#include "core/error.h"

namespace mjnav::agent {

torch::Device DeviceNamed(const std::string& name) { return name == "cuda" ? torch::kCUDA : torch::kCPU; }

void CheckDeviceAvailable(const std::string& name) {
  if (name == "cuda")
    MJNAV_CHECK(torch::cuda::is_available(), "--device cuda: no CUDA device (this LibTorch is CPU-only, or no GPU)");
}

}  // namespace mjnav::agent
