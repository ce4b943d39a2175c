#pragma once
// Training and inference speed of NeoNav and the learned baselines for both presets (mjnav
// bench-train), on random inputs of the real shapes or a synthetic house; each figure with a
// baseline measured in the same run.

#include <string>
#include <vector>

namespace mjnav::bench {

struct BenchTrainOptions {
  int batch = 64;
  double seconds = 3.0;  ///< time spent on each measurement (at least one step)
  std::string part = "all";    ///< neonav, baselines or all
  std::string preset = "all";  ///< cpu, paper or all
  std::vector<std::string> agents;  ///< the baselines to time; empty: every one
};

void BenchTrain(const BenchTrainOptions& options);
/// The learned baselines, each agent and preset: updates/s and environment steps/s of the
/// actor-critic loop (batched environments against one), decisions/s (batched against one at a
/// time), and the paper schedule's hours at that rate.
void BenchBaselines(const BenchTrainOptions& options);

}  // namespace mjnav::bench
