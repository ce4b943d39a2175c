#pragma once
// Checkpoints (torch), of every learned agent: checkpoint.pt holds the encoder, the heads
// (NeoNav) or the agent network (the baselines), the optimiser state and a JSON string "meta" with
// the full model config, the training options and the progress. NeoNav's run loading:
// agent/neonav/neonav_run.h.

#include <filesystem>
#include <utility>
#include <vector>

#include <torch/torch.h>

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

}  // namespace mjnav::agent
