#include "benchmark/optimal_moves.h"

namespace mjnav::benchmark {

uint8_t MovesCloser(const dataset::Dataset& data, const std::vector<int>& steps, int state,
                    std::array<int, kNumActions>* next_view) {
  uint8_t optimal = 0;
  for (int a = 0; a < kNumMoves; ++a) {
    const int t = data.next[state][a];
    if (t >= 0 && steps[t] >= 0 && steps[t] == steps[state] - 1) {
      optimal |= uint8_t(1u << a);
      if (next_view) (*next_view)[a] = t;
    }
  }
  return optimal;
}

}  // namespace mjnav::benchmark
