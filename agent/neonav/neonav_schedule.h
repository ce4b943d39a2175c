#pragma once
// NeoNav's training recipes, as `mjnav train --schedule` names them: "paper" (SGD with momentum
// at the paper's rates, stage 1 up to 30 epochs) and "cpu" (the demo's: Adam at 1e-3, a short
// stage 1 and ten stage-2 epochs). Flags given override a recipe's values. No torch here.

#include <string>

namespace mjnav::agent {

struct NeoNavSchedule {
  std::string optimizer;
  double stage1_lr = 0;
  double stage2_lr = 0;
  int stage1_epochs = 0;
  int stage2_epochs = 0;

  /// The recipe `name` (paper: TrainOptions' defaults; or cpu); throws for another.
  static NeoNavSchedule For(const std::string& name);
};

}  // namespace mjnav::agent
