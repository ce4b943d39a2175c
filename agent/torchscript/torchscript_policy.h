#pragma once
// Bring your own agent: any TorchScript module (torch.jit.save from PyTorch) as a benchmark
// policy, batched like every other agent. No torch in this header. The input contract
// (README "Bring your own agent"):
//
//   forward(views: Tensor[B, K, C, H, W] float32, goal: Tensor, prev_action: Tensor[B] int64)
//       -> Tensor[B, 7] action logits (move_forward, move_back, move_left, move_right,
//          rotate_ccw, rotate_cw, stop)
//
// views are the K views at the node from the agent's heading (every (views per node / K)-th
// rotate_ccw step), as the datasets store them: depth in metres (0 = no return) for
// "depth" (C = 1), RGB as 0..255 for "rgb" (C = 3), both for "rgbd" (C = 4: R, G, B, depth);
// goal is the target view Tensor[B, C, H, W] the same way, or for a module with
// mjnav_goal = "label" a one-hot Tensor[B, 5] over the semantic suite's categories;
// prev_action is -1 at an episode start. The module's attributes say what it takes:
// mjnav_modality (str, default "depth"), mjnav_views (int, default 1), mjnav_goal (str,
// "view" or "label", default "view"), mjnav_name (str, its name in tables, default the
// file's stem), mjnav_stochastic (bool, default false: the most probable action is taken).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "benchmark/policy.h"

namespace mjnav::agent {

/// What a TorchScript agent may cost: it is the user's code, so it runs in its own process
/// (`mjnav torchscript-serve`, started from `executable`), which dies, not bench, when the
/// module crashes, and is killed when one call (loading included) runs past `call_seconds` or
/// needs more than `memory_gb` of memory (an address-space cap, not applied under
/// AddressSanitizer).
struct TorchScriptLimits {
  std::string executable;     ///< the mjnav binary (/proc/self/exe)
  double call_seconds = 60;   ///< bench --agent-timeout
  double memory_gb = 8;       ///< bench --agent-memory-gb
};

/// Starts the agent's process, which loads `module_file` with torch::jit::load and the views of
/// `dataset_files` (scene i = file i) and answers one decision before this returns; fails
/// naming the file when it is not a TorchScript module, an attribute has the wrong type or
/// value, a dataset lacks the modality or cannot feed K views, or a limit is passed.
std::unique_ptr<benchmark::Policy> LoadTorchScriptPolicy(const std::filesystem::path& module_file,
                                                         const std::vector<std::filesystem::path>& dataset_files,
                                                         const std::string& device, const TorchScriptLimits& limits);

/// The agent's process (`mjnav torchscript-serve`): caps its memory, loads the module and the
/// datasets, then answers the queries that arrive on file descriptor 3 on descriptor 4 until
/// 3 is closed. Returns the exit status.
int ServeTorchScript(const std::filesystem::path& module_file, const std::vector<std::filesystem::path>& dataset_files,
                     const std::string& device, double memory_gb);

}  // namespace mjnav::agent
