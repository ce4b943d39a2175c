#pragma once
// The HDF5 scene dumps of Zhu et al.'s target-driven navigation code (TD-A3C), one file per
// scene: observation (N x H x W x 3 uint8), location (N x 2, m), rotation (N, degrees),
// graph (N x A int32, destination state, -1 = collision), shortest_path_distance (N x N int32
// actions, -1 = unreachable), resnet_feature (N x 1 x D float32) when an encoder gave features.
// Their scene loader reads graph[state][action] with their four actions and tiles
// resnet_feature[state][k] over its history.

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.h"

namespace mjnav::dataset {

struct ThorExportOptions {
  /// "mjnav": our six motion actions, rotation = our heading (counter-clockwise from +x);
  /// "zhu": Zhu et al.'s four (MoveAhead, RotateRight, RotateLeft, MoveBack) and AI2-THOR's
  /// rotation (clockwise from +z, which is our +y: 90 - heading).
  std::string actions = "mjnav";
  int feature_dim = 0;
  std::vector<float> features;  ///< states x feature_dim, or empty
};

/// Our motion actions in the order of `options.actions`.
std::vector<int> ThorActions(const std::string& actions);

/// Fewest actions of `actions` between every pair of states (BFS over `next`), -1 where
/// unreachable.
std::vector<int32_t> AllPairsSteps(const Dataset& data, const std::vector<int>& actions);

/// Writes `data` (views needed for `observation`) as `path`, which appears only when complete.
void ExportThorH5(const Dataset& data, const std::filesystem::path& path, const ThorExportOptions& options = {});

}  // namespace mjnav::dataset
