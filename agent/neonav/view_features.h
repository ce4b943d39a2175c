#pragma once
// A trained run's encoder applied to every view of a dataset: the features other tools take in
// place of ResNet-50's (THOR-h5's resnet_feature). No torch here.

#include <filesystem>
#include <vector>

#include "dataset/dataset.h"

namespace mjnav::agent {

struct ViewFeatures {
  int dim = 0;
  std::vector<float> values;  ///< states x dim
};

/// f(x) of every view of `data` (read with its views from `where`) by `run_dir`'s encoder, on
/// the CPU; fails naming the run or the dataset when the views do not fit the model.
ViewFeatures EncodeViews(const std::filesystem::path& run_dir, const dataset::Dataset& data, const std::string& where);

}  // namespace mjnav::agent
