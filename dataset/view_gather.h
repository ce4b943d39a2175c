#pragma once
// Observations as arrays: the K views at a state (dataset/node_views.h) or one view, copied
// out of the datasets' views into caller-owned buffers, for the Python environment and the
// timing of its stepping (bench/python_env.py). No torch.

#include <cstdint>
#include <string>
#include <vector>

#include "dataset/dataset.h"

namespace mjnav::dataset {

/// "depth", "rgb", "rgbd" (rgb and depth), "semantic", or a list as Modalities::Parse takes it;
/// `flag` names the option in errors.
Modalities ObservationModalities(const std::string& name, const std::string& flag);

class ViewGather {
 public:
  /// Fails naming `files[i]` when a scene lacks views of `modalities`, when its images differ in
  /// size from the first scene's, or when `k` cannot divide its views per node.
  ViewGather(const std::vector<const Dataset*>& scenes, const std::vector<std::string>& files, int k,
             const Modalities& modalities);

  int k() const { return k_; }
  int width() const { return width_; }
  int height() const { return height_; }
  const Modalities& modalities() const { return modalities_; }

  /// The K views at `state` of `scenes[scene]`, from its heading counter-clockwise: rgb
  /// K x H x W x 3, depth K x H x W (metres), semantic K x H x W; a null buffer is skipped.
  void Node(int scene, int state, uint8_t* rgb, float* depth, int32_t* semantic) const;
  /// The one view of `state` (a target view), as Node's first.
  void One(int scene, int state, uint8_t* rgb, float* depth, int32_t* semantic) const;

 private:
  std::vector<const Dataset*> scenes_;
  std::vector<std::vector<int>> node_views_;  ///< per scene, state s's K views at s * K
  int k_ = 1, width_ = 0, height_ = 0;
  Modalities modalities_;
};

}  // namespace mjnav::dataset
