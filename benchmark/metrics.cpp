#include "benchmark/metrics.h"

#include <algorithm>
#include <limits>

namespace mjnav::benchmark {

Scores Score(const std::vector<EpisodeResult>& episodes) {
  Scores s;
  s.episodes = int(episodes.size());
  int stops_inside = 0;
  for (const auto& e : episodes) {
    s.stops += e.stopped;
    s.reached += e.reached;
    stops_inside += e.stopped && e.success;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.stop_precision = s.stops > 0 ? double(stops_inside) / s.stops : nan;
  s.stop_recall = s.reached > 0 ? double(stops_inside) / s.reached : nan;
  if (episodes.empty()) return s;
  for (const auto& e : episodes) {
    s.collisions += e.collisions;
    s.length += double(e.actions.size());
    if (!e.success) continue;
    s.success_rate += 1;
    const double l = e.geodesic_m, p = e.path_m;
    // L = 0 (a turn on the spot, or a goal at the start's location): 1 for a path that stays
    // there, 0 for any detour, the limit of L / max(P, L) either way.
    s.spl_metric += std::max(p, l) > 0 ? l / std::max(p, l) : 1.0;
    // Actions that move or turn; the final stop is not part of the path.
    const double la = e.shortest_actions;
    const double pa = double(std::count_if(e.actions.begin(), e.actions.end(), [](int a) { return a != kStop; }));
    s.spl_actions += std::max(pa, la) > 0 ? la / std::max(pa, la) : 1.0;
  }
  const double n = double(episodes.size());
  s.success_rate /= n;
  s.spl_metric /= n;
  s.spl_actions /= n;
  s.collisions /= n;
  s.length /= n;
  return s;
}

}  // namespace mjnav::benchmark
