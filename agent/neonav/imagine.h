#pragma once
// NeoNav's imagined next observation: with the paper's full generator (--pixel-decoder), the
// image decoded from z next to the current view and the real next view. No torch here.

#include <filesystem>
#include <string>
#include <vector>

namespace mjnav::agent {

struct ImaginedView {
  int width = 64, height = 64;
  int channels = 0;            ///< of the model input: 2 depth + mask, 3 RGB, 5 RGB-D
  std::string modality;
  int action = 0;              ///< the classifier's most probable action
  int next_state = 0;          ///< where that action leads (the state itself for stop/collision)
  std::vector<float> current;  ///< model inputs, channels x height x width, in [0, 1]
  std::vector<float> imagined;
  std::vector<float> real;
};

/// Runs `run_dir`'s model at `state` towards `target` of `dataset_file`; fails naming the run
/// when it was trained without the pixel decoder.
ImaginedView Imagine(const std::filesystem::path& run_dir, const std::filesystem::path& dataset_file,
                     int state, int target);

}  // namespace mjnav::agent
