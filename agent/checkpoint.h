#pragma once
// Checkpoints (torch): checkpoint.pt holds the encoder, the heads (NeoNav) or the agent network
// (the baselines), the optimiser state and a JSON string "meta" with the full model config, the
// training options and the progress.

#include <filesystem>
#include <utility>
#include <vector>

#include "agent/goal_checker.h"
#include "agent/neonav_model.h"
#include "core/json_io.h"

namespace mjnav::agent {

inline constexpr const char* kNeoNavCheckpointFormat = "mjnav-neonav-checkpoint";
inline constexpr const char* kAgentCheckpointFormat = "mjnav-agent-checkpoint";  ///< the baselines'

/// The "meta" JSON of a checkpoint of `format`; a file that is not one fails naming it (and
/// which agent's checkpoint it is instead).
Json ReadCheckpointMeta(const std::filesystem::path& file, const std::string& format = kNeoNavCheckpointFormat);

/// The agent of any mjnav checkpoint: "neonav" or a baseline's --agent name.
std::string CheckpointAgent(const std::filesystem::path& file);

/// Writes `archive` to `file` atomically; serialised in memory first, as LibTorch's own file
/// writer throws from its destructor when the disk is full.
void WriteArchiveFile(const std::filesystem::path& file, torch::serialize::OutputArchive& archive);

/// Loads each module's weights from the archive of that name in `file` (modules built with the
/// checkpoint's config); fails naming the file when they do not fit.
void LoadModules(const std::filesystem::path& file,
                 const std::vector<std::pair<const char*, torch::nn::Module*>>& modules);

/// Loads the weights into modules built with the checkpoint's config; `checker` too when given
/// (a run trained with a goal checker).
void LoadWeights(const std::filesystem::path& file, Encoder& encoder, NeoNavHeads& heads,
                 GoalChecker* checker = nullptr);

/// The goal checker of a config that has one, built to fit the encoder's features and K.
GoalChecker MakeGoalChecker(const ModelConfig& config);

/// A trained run ready to act: its config, input modality and modules (eval mode, on `device`).
struct LoadedRun {
  ModelConfig config;
  std::string modality;
  Encoder encoder{nullptr};
  NeoNavHeads heads{nullptr};
  GoalChecker checker{nullptr};  ///< when config.goal_checker > 0
  double checker_threshold = 0.5;
};
/// Fails naming `run_dir` when it holds no checkpoint.pt.
LoadedRun LoadRun(const std::filesystem::path& run_dir, torch::Device device = torch::kCPU);

/// f(x) of every image [N, C, H, W], encoded in batches without gradients, on `device`.
torch::Tensor EncodeAll(Encoder& encoder, const torch::Tensor& images, torch::Device device);

}  // namespace mjnav::agent
