#include "benchmark/episodes.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <tuple>

#include "benchmark/scene_graph.h"
#include "benchmark/task_sampler.h"
#include "core/error.h"

namespace mjnav::benchmark {

std::vector<int> PreferenceOrder(const ActionProbabilities& p, bool stochastic, bool allow_stop, Rng& rng) {
  std::vector<int> order;
  std::vector<double> weight(kNumActions);
  for (int a = 0; a < kNumActions; ++a) weight[a] = (a == kStop && !allow_stop) ? 0.0 : std::max(0.0f, p[a]);
  if (!stochastic) {
    std::vector<int> all(kNumActions);
    std::iota(all.begin(), all.end(), 0);
    std::stable_sort(all.begin(), all.end(), [&](int a, int b) { return weight[a] > weight[b]; });
    for (int a : all)
      if (a != kStop || allow_stop) order.push_back(a);
    return order;
  }
  std::vector<int> left;
  for (int a = 0; a < kNumActions; ++a)
    if (a != kStop || allow_stop) left.push_back(a);
  while (!left.empty()) {
    double total = 0;
    for (int a : left) total += weight[a];
    size_t pick = 0;
    if (total > 0) {
      double u = Uniform01(rng) * total;
      while (pick + 1 < left.size() && u >= weight[left[pick]]) u -= weight[left[pick++]];
    } else {
      pick = size_t(UniformInt(rng, int(left.size())));
    }
    order.push_back(left[pick]);
    left.erase(left.begin() + long(pick));
  }
  return order;
}

namespace {

/// Distances to one target view, shared by every task towards it.
struct TargetDistances {
  std::vector<double> geodesic;  ///< per node, m
  std::vector<int> actions;      ///< per state
};

/// The states inside one goal region: of a target view, or of a semantic label (then the same
/// for every task of that label in the scene, whichever view is nearest its start).
std::vector<char> GoalRegion(const dataset::Dataset& d, const Task& t, const EpisodeSettings& settings) {
  std::vector<char> inside(size_t(d.num_states()), 0);
  if (t.goal_label >= 0) {
    std::vector<int> near = ActionsToAny(d, dataset::CategoryViews(d, SemanticCategories().at(size_t(t.goal_label))));
    for (int s = 0; s < d.num_states(); ++s) inside[size_t(s)] = near[s] >= 0 && near[s] <= settings.semantic_steps;
  } else {
    for (int s = 0; s < d.num_states(); ++s)
      inside[size_t(s)] = InGoalRegion(d, s, t.target, settings.success_distance, settings.success_angle_deg);
  }
  return inside;
}

}  // namespace

std::vector<EpisodeResult> RunEpisodes(const std::vector<const dataset::Dataset*>& scenes,
                                       const std::vector<Task>& tasks, Policy& policy,
                                       const EpisodeSettings& settings, ProgressBar* progress,
                                       const std::vector<size_t>& numbers) {
  MJNAV_CHECK(numbers.empty() || numbers.size() == tasks.size(),
              "RunEpisodes: " << numbers.size() << " task numbers for " << tasks.size() << " tasks");
  std::vector<EpisodeResult> results(tasks.size());
  std::vector<int> state(tasks.size()), prev(tasks.size(), -1);
  std::vector<Rng> rngs;
  std::vector<size_t> active;
  // Computed once however many tasks share them.
  std::map<std::pair<int, int>, TargetDistances> distances;     // (scene, target)
  std::map<std::tuple<int, int, int>, std::vector<char>> regions;  // (scene, label, target or -1)
  std::vector<const std::vector<char>*> region_of(tasks.size());
  for (size_t i = 0; i < tasks.size(); ++i) {
    const Task& t = tasks[i];
    MJNAV_CHECK(t.scene >= 0 && t.scene < int(scenes.size()), "task " << i << ": scene " << t.scene << " out of range");
    const dataset::Dataset& d = *scenes[t.scene];
    MJNAV_CHECK(t.start >= 0 && t.start < d.num_states() && t.target >= 0 && t.target < d.num_states(),
                "task " << i << ": start " << t.start << " or target " << t.target << " is not a state of "
                        << d.scene << " (" << d.num_states() << " states)");
    auto dist = distances.find({t.scene, t.target});
    if (dist == distances.end())
      dist = distances.emplace(std::make_pair(t.scene, t.target),
                               TargetDistances{GeodesicTo(d, d.node[t.target]), ActionsTo(d, t.target)}).first;
    auto key = std::make_tuple(t.scene, t.goal_label, t.goal_label >= 0 ? -1 : t.target);
    auto region = regions.find(key);
    if (region == regions.end()) region = regions.emplace(key, GoalRegion(d, t, settings)).first;
    region_of[i] = &region->second;
    results[i].task = t;
    results[i].states = {t.start};
    results[i].geodesic_m = dist->second.geodesic[d.node[t.start]];
    results[i].shortest_actions = dist->second.actions[t.start];
    state[i] = t.start;
    results[i].reached = (*region_of[i])[size_t(t.start)];
    rngs.push_back(ChildRng(settings.seed, numbers.empty() ? i : numbers[i]));
    if (!settings.stop && (*region_of[i])[size_t(t.start)]) {
      results[i].success = true;
      if (!settings.full_budget) continue;
    }
    active.push_back(i);
  }
  for (int step = 0; step < settings.max_steps && !active.empty(); ++step) {
    std::vector<PolicyQuery> queries;
    for (size_t i : active)
      queries.push_back({tasks[i].scene, state[i], tasks[i].target, prev[i], tasks[i].goal_label, int(i), step});
    std::vector<ActionProbabilities> probs = policy.Act(queries);
    MJNAV_CHECK(probs.size() == queries.size(), policy.name() << ": returned " << probs.size() << " answers for "
                                                              << queries.size() << " queries");
    const bool allow_stop = settings.stop && !settings.full_budget;
    std::vector<size_t> still;
    for (size_t q = 0; q < active.size(); ++q) {
      const size_t i = active[q];
      const dataset::Dataset& d = *scenes[tasks[i].scene];
      const std::vector<char>& inside = *region_of[i];
      EpisodeResult& r = results[i];
      int chosen = kStop, next = state[i];
      for (int a : PreferenceOrder(probs[q], policy.stochastic(), allow_stop, rngs[i])) {
        if (a == kStop) break;
        int t = d.next[state[i]][a];
        if (t >= 0) {
          chosen = a;
          next = t;
          break;
        }
        ++r.collisions;  // preferred, but it collides: the next preference instead
      }
      r.actions.push_back(chosen);
      prev[i] = chosen;
      if (chosen == kStop) {
        r.stopped = true;
        r.success = inside[size_t(state[i])];
        r.states.push_back(state[i]);
        continue;  // the episode ends either way
      }
      // Between locations, as L is: AVD's images of one location lie up to 12 cm apart, and a
      // turn on the spot travels nothing.
      r.path_m += (d.node_position[d.node[next]] - d.node_position[d.node[state[i]]]).norm();
      state[i] = next;
      r.states.push_back(next);
      if (inside[size_t(next)]) r.reached = true;
      if (!settings.stop && inside[size_t(next)]) {
        r.success = true;
        if (!settings.full_budget) continue;
      }
      still.push_back(i);
    }
    active = still;
    if (progress) {
      progress->SetNote(std::to_string(tasks.size() - active.size()) + "/" + std::to_string(tasks.size()) + " episodes done");
      progress->Update(step + 1);
    }
  }
  if (progress) {
    progress->SetNote(std::to_string(tasks.size()) + " episodes done");
    progress->Update(settings.max_steps);
  }
  return results;
}

}  // namespace mjnav::benchmark
