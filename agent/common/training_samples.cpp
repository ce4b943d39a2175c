#include "agent/common/training_samples.h"

#include <functional>

#include "benchmark/scene_graph.h"
#include "core/error.h"

namespace mjnav::agent {

std::vector<int64_t> AllNodeViews(const dataset::Dataset& data, int k, int64_t offset) {
  std::vector<int64_t> all;
  all.reserve(size_t(data.num_states()) * size_t(k));
  for (int s = 0; s < data.num_states(); ++s)
    for (int v : NodeViews(data, s, k)) all.push_back(offset + v);
  return all;
}

uint8_t OptimalActions(const dataset::Dataset& data, const std::vector<int>& steps, int state, int target,
                       const SampleOptions& options, std::array<int, kNumActions>* next_view) {
  if (next_view) next_view->fill(-1);
  const bool stop_here = state == target || (options.stop_in_goal_region &&
                                             options.stop_region.Contains(data, state, target));
  if (!stop_here) return MovesCloser(data, steps, state, next_view);
  if (next_view) (*next_view)[kStop] = state;
  return uint8_t(1u << kStop);
}

namespace {

/// The samples towards one goal: `steps` are the fewest actions to it per state, `stop_here`
/// says where stop is the label.
void AppendSamples(const dataset::Dataset& data, int scene, const std::vector<int>& steps,
                   const std::function<bool(int)>& stop_here, int target, int label, const SampleOptions& options,
                   Rng& rng, std::vector<TrainingSample>& out) {
  const int n = data.num_states();
  // Shortest-path predecessors of each state: (p, a) with next[p][a] = s, steps[p] = steps[s] + 1.
  std::vector<std::vector<std::pair<int, int>>> before(static_cast<size_t>(n));
  for (int p = 0; p < n; ++p) {
    if (steps[p] <= 0) continue;
    for (int a = 0; a < kNumMoves; ++a) {
      int s = data.next[p][a];
      if (s >= 0 && steps[s] == steps[p] - 1) before[size_t(s)].push_back({p, a});
    }
  }
  for (int s = 0; s < n; ++s) {
    if (steps[s] < 0) continue;
    TrainingSample x;
    x.scene = scene;
    x.state = s;
    x.target = target;
    x.label = label;
    x.next_view.fill(-1);
    if (stop_here(s)) {
      x.optimal = uint8_t(1u << kStop);
      x.next_view[kStop] = s;
    } else {
      x.optimal = MovesCloser(data, steps, s, &x.next_view);
    }
    const bool start = Uniform01(rng) < options.start_fraction;
    if (!start && !before[size_t(s)].empty())
      x.prev_action = before[size_t(s)][size_t(UniformInt(rng, int(before[size_t(s)].size())))].second;
    out.push_back(x);
  }
}

}  // namespace

std::vector<TrainingSample> MakeTrainingSamples(const dataset::Dataset& data, int scene,
                                                const std::vector<int>& targets,
                                                const SampleOptions& options, Rng& rng) {
  std::vector<TrainingSample> out;
  for (int g : targets) {
    MJNAV_CHECK(g >= 0 && g < data.num_states(), data.scene << ": target state " << g << " out of range");
    std::vector<int> steps = benchmark::ActionsTo(data, g);
    auto stop_here = [&](int s) {
      return s == g || (options.stop_in_goal_region &&
                        options.stop_region.Contains(data, s, g));
    };
    AppendSamples(data, scene, steps, stop_here, g, -1, options, rng, out);
  }
  return out;
}

std::vector<TrainingSample> MakeLabelSamples(const dataset::Dataset& data, int scene,
                                             const std::vector<std::string>& categories,
                                             const SampleOptions& options, int semantic_steps, Rng& rng) {
  std::vector<TrainingSample> out;
  for (size_t c = 0; c < categories.size(); ++c) {
    const std::vector<int> views = dataset::CategoryViews(data, categories[c]);
    if (views.empty()) continue;
    std::vector<int> steps = benchmark::ActionsToAny(data, views);
    auto stop_here = [&](int s) { return options.stop_in_goal_region ? steps[s] <= semantic_steps : steps[s] == 0; };
    AppendSamples(data, scene, steps, stop_here, -1, int(c), options, rng, out);
  }
  return out;
}

}  // namespace mjnav::agent
