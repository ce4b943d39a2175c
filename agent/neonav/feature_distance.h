#pragma once
// The training-free goal rule the stop probe measures learned stopping against
// (docs/PROTOCOL.md, "Learning to stop"): how close the front view's frozen encoder feature is
// to the target view's. No torch in this header.

#include <filesystem>
#include <memory>
#include <vector>

#include "benchmark/policy.h"

namespace mjnav::agent {

/// A scorer over a NeoNav run's encoder: StopScores are minus the Euclidean distance between
/// f(front view) and f(target view). It ranks states, it does not act: Act gives the six
/// moves alike and never stops.
std::unique_ptr<benchmark::Policy> LoadFeatureDistanceScorer(const std::filesystem::path& run_dir,
                                                             const std::vector<std::filesystem::path>& dataset_files);

}  // namespace mjnav::agent
