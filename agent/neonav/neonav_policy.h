#pragma once
// NeoNav as a benchmark policy: a trained run's checkpoint over given datasets, every view's
// feature encoded once per scene, decisions batched. No torch in this header.

#include <filesystem>
#include <memory>
#include <vector>

#include "benchmark/policy.h"

namespace mjnav::agent {

/// Loads `run_dir`/checkpoint.pt and the views of `dataset_files` (scene i = file i); fails
/// naming the file when the run has no checkpoint or a dataset lacks the run's modality or K.
std::unique_ptr<benchmark::Policy> LoadNeoNavPolicy(const std::filesystem::path& run_dir,
                                                    const std::vector<std::filesystem::path>& dataset_files,
                                                    const std::string& device = "cpu");

}  // namespace mjnav::agent
