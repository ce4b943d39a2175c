#pragma once
// Success rate and SPL (Anderson et al. 2018) with metric lengths, and SPL in actions as the
// NeoNav authors' code counts it, over a set of episodes.

#include <vector>

#include "benchmark/episodes.h"

namespace mjnav::benchmark {

struct Scores {
  int episodes = 0;
  double success_rate = 0;
  double spl_metric = 0;   ///< mean of S * L / max(P, L), L geodesic m, P metres travelled (Habitat's)
  double spl_actions = 0;  ///< the same with L = fewest actions, P = actions taken but the stop (the paper's)
  double collisions = 0;   ///< per episode
  double length = 0;       ///< actions per episode
  /// How well an agent stops (stop on): of the episodes it ended with `stop`, the share inside
  /// the goal region (precision), and of the episodes that reached the region, the share it
  /// stopped in (recall). NaN where nothing was counted (no stop issued; none reached the region).
  int stops = 0;           ///< episodes ended by stop
  int reached = 0;         ///< episodes that visited the goal region (the start included)
  double stop_precision = 0;
  double stop_recall = 0;
};

Scores Score(const std::vector<EpisodeResult>& episodes);

}  // namespace mjnav::benchmark
