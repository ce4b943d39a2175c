#pragma once
// The optimiser state in a checkpoint, keyed by each parameter's place in the optimiser's
// parameter groups. LibTorch's own Optimizer::save keys the state by the tensors' heap
// addresses, so two identical runs wrote different checkpoint bytes.

#include <torch/torch.h>

namespace mjnav::agent {

/// Writes SGD (momentum buffers) or Adam (step, moments) state to `archive`.
void SaveOptimizerState(const torch::optim::Optimizer& optimizer,
                        torch::serialize::OutputArchive& archive);

/// Restores what SaveOptimizerState wrote into an optimiser over the same parameters.
void LoadOptimizerState(torch::optim::Optimizer& optimizer,
                        torch::serialize::InputArchive& archive);

}  // namespace mjnav::agent
