#include "agent/training_samples.h"

#include "benchmark/scene_graph.h"
#include "core/error.h"

namespace mjnav::agent {

void CheckModelViews(const dataset::Dataset& data, int k, const std::string& where) {
  MJNAV_CHECK(k >= 1 && data.grid.views % k == 0,
              where << ": " << data.grid.views << " views per node cannot feed a model of " << k
                    << " views (K must divide " << data.grid.views << "; train with --views)");
}

std::vector<int> NodeViews(const dataset::Dataset& data, int state, int k) {
  CheckModelViews(data, k, data.scene);
  const int stride = data.grid.views / k;
  std::vector<int> views = {state};
  int s = state;
  for (int i = 1; i < data.grid.views; ++i) {
    s = data.next[s][kRotateCcw];
    MJNAV_CHECK(s >= 0 && data.node[s] == data.node[state],
                data.scene << ": state " << state << ": rotate_ccw does not stay at its node");
    if (i % stride == 0) views.push_back(s);
  }
  return views;
}

uint8_t OptimalActions(const dataset::Dataset& data, const std::vector<int>& steps, int state, int target,
                       const SampleOptions& options, std::array<int, kNumActions>* next_view) {
  if (next_view) next_view->fill(-1);
  const bool stop_here = state == target || (options.stop_in_goal_region &&
                                             benchmark::InGoalRegion(data, state, target, options.stop_radius_m,
                                                                     options.stop_angle_deg));
  if (stop_here) {
    if (next_view) (*next_view)[kStop] = state;
    return uint8_t(1u << kStop);
  }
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

std::vector<TrainingSample> MakeTrainingSamples(const dataset::Dataset& data, int scene,
                                                const std::vector<int>& targets,
                                                const SampleOptions& options, Rng& rng) {
  const int n = data.num_states();
  std::vector<TrainingSample> out;
  for (int g : targets) {
    MJNAV_CHECK(g >= 0 && g < n, data.scene << ": target state " << g << " out of range");
    std::vector<int> steps = benchmark::ActionsTo(data, g);
    // Shortest-path predecessors of each state: (p, a) with next[p][a] = s, steps[p] = steps[s] + 1.
    std::vector<std::vector<std::pair<int, int>>> before(n);
    for (int p = 0; p < n; ++p) {
      if (steps[p] <= 0) continue;
      for (int a = 0; a < kNumMoves; ++a) {
        int s = data.next[p][a];
        if (s >= 0 && steps[s] == steps[p] - 1) before[s].push_back({p, a});
      }
    }
    for (int s = 0; s < n; ++s) {
      if (steps[s] < 0) continue;
      TrainingSample x;
      x.scene = scene;
      x.state = s;
      x.target = g;
      x.optimal = OptimalActions(data, steps, s, g, options, &x.next_view);
      const bool start = Uniform01(rng) < options.start_fraction;
      if (!start && !before[s].empty()) x.prev_action = before[s][UniformInt(rng, int(before[s].size()))].second;
      out.push_back(x);
    }
  }
  return out;
}

}  // namespace mjnav::agent
