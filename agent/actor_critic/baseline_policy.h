#pragma once
// A trained actor-critic baseline as a benchmark policy: the run's best weights over given
// datasets, every view encoded once per scene by the run's own copy of the shared encoder,
// decisions batched, memory kept per episode. No torch in this header.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "benchmark/policy.h"

namespace mjnav::agent {

/// Loads `run_dir`'s best.pt (else checkpoint.pt) and the views of `dataset_files` (scene i =
/// file i); `expected_agent`, when given, is the --agent name the run must be of. Scenes the
/// agent has a head for (TD-A3C's training scenes) use it; the others use the shared head.
std::unique_ptr<benchmark::Policy> LoadBaselinePolicy(const std::filesystem::path& run_dir,
                                                      const std::vector<std::filesystem::path>& dataset_files,
                                                      const std::string& expected_agent = "",
                                                      const std::string& device = "cpu");

}  // namespace mjnav::agent
