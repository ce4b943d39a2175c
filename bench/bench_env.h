#pragma once
// Episode speed on the test scenes' graphs (mjnav bench-env): environment steps/s with the
// random agent and NeoNav episodes/s, batched against one episode per policy call, in the same run.

#include <string>

namespace mjnav::bench {

struct BenchEnvOptions {
  std::string data, split;  ///< dataset folder and split.json (its test scenes are used)
  std::string neonav;       ///< a NeoNav run folder to time as well; empty: the random agent only
  int tasks = 5000;         ///< episodes (cross-scene tasks, stop off, 100 steps at most)
  int baseline_tasks = 200; ///< episodes run one per call for the baseline
};

void BenchEnv(const BenchEnvOptions& options);

}  // namespace mjnav::bench
