#include "agent/common/compute_threads.h"

#include <dlfcn.h>

#include <torch/torch.h>

namespace mjnav::agent {

void SetComputeThreads(int threads) {
  torch::set_num_threads(threads);
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
}

}  // namespace mjnav::agent
