#include "agent/neonav/neonav_schedule.h"

#include "agent/neonav/train.h"
#include "core/error.h"

namespace mjnav::agent {

NeoNavSchedule NeoNavSchedule::For(const std::string& name) {
  MJNAV_CHECK(name == "paper" || name == "cpu", "--schedule: '" << name << "' (expected paper or cpu)");
  const TrainOptions paper;  // its defaults are the paper's recipe
  NeoNavSchedule s{paper.optimizer, paper.stage1_lr, paper.stage2_lr, paper.stage1_epochs, paper.stage2_epochs};
  if (name == "cpu") {
    s.optimizer = "adam";
    s.stage1_lr = 1e-3;
    s.stage2_lr = 1e-3;
    s.stage1_epochs = 2;
    s.stage2_epochs = 10;
  }
  return s;
}

}  // namespace mjnav::agent
