#pragma once
// Images as model inputs (torch): depth normalised to [0, 1] over 10 m and stacked with its
// validity mask (2 channels), RGB in [0, 1] (3), RGB-D as RGB + depth + mask (5).

#include <string>

#include <torch/torch.h>

#include "dataset/dataset.h"

namespace mjnav::agent {

inline constexpr float kDepthRange = 10.0f;  ///< m; depth / kDepthRange, clipped to 1

/// [S, C, H, W] float inputs of every state of `data` (views loaded); `where` names the file.
torch::Tensor ModelInputs(const dataset::Dataset& data, const std::string& modality,
                          const std::string& where);

/// The inputs of an agent whose features are the images themselves (its registry row's
/// takes_images: TD-Semantic's): "semantic" is 6 masks from the rendered instance segmentation (one per
/// benchmark::SemanticCategories() category, then one of every other object: our ground-truth
/// stand-in for the reference's off-the-shelf detector), else ModelInputs' depth, rgb or rgbd.
int ImageFeatureChannels(const std::string& modality);
torch::Tensor ImageFeatureInputs(const dataset::Dataset& data, const std::string& modality, const std::string& where);

}  // namespace mjnav::agent
