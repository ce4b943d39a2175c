#include "benchmark/episodes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <tuple>

#include "benchmark/scene_graph.h"
#include "benchmark/task_goals.h"
#include "benchmark/task_sampler.h"
#include "core/error.h"

namespace mjnav::benchmark {

void CheckActionProbabilities(const float* p, const std::string& who, const std::string& which) {
  double sum = 0;
  for (int a = 0; a < kNumActions; ++a) {
    MJNAV_CHECK(std::isfinite(p[a]) && p[a] >= 0, who << "probability " << p[a] << " of action " << a << " for "
                                                      << which << " is not a finite non-negative number");
    sum += p[a];
  }
  MJNAV_CHECK(sum > 0, who << "the probabilities for " << which << " are all 0");
}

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

/// The states inside one goal region: of a target view, or of a semantic label (then the same
/// for every task of that label in the scene, whichever view is nearest its start).
std::vector<char> GoalRegionStates(const dataset::Dataset& d, const Task& t, const EpisodeSettings& settings) {
  if (t.goal_label >= 0) return SemanticGoalRegion(d, t.goal_label, settings.semantic_steps);
  std::vector<char> inside(size_t(d.num_states()), 0);
  for (int s = 0; s < d.num_states(); ++s)
    inside[size_t(s)] = settings.region.Contains(d, s, t.target);
  return inside;
}

/// An episode's start: its first state, the distances, whether it starts inside the goal
/// region. Returns whether it runs (false: stop off and it starts inside, so it is done).
bool BeginEpisode(EpisodeResult& r, const Task& t, const dataset::Dataset& d, const TargetDistances& dist,
                  const std::vector<char>& inside, const EpisodeSettings& settings) {
  r.task = t;
  r.states = {t.start};
  r.geodesic_m = dist.geodesic[d.node[t.start]];
  r.shortest_actions = dist.actions[t.start];
  r.reached = inside[size_t(t.start)];
  if (!settings.stop && inside[size_t(t.start)]) {
    r.success = true;
    if (!settings.full_budget) return false;
  }
  return true;
}

/// Takes `chosen` (stop, or a move that does not collide) from the episode's last state.
/// Returns whether the episode goes on.
bool TakeAction(EpisodeResult& r, const dataset::Dataset& d, const std::vector<char>& inside, int chosen,
                const EpisodeSettings& settings) {
  const int here = r.states.back();
  r.actions.push_back(chosen);
  if (chosen == kStop) {
    r.stopped = true;
    r.success = inside[size_t(here)];
    r.states.push_back(here);
    return false;  // the episode ends either way
  }
  const int next = d.next[here][chosen];
  // Between locations, as L is: AVD's images of one location lie up to 12 cm apart, and a
  // turn on the spot travels nothing.
  r.path_m += (d.node_position[d.node[next]] - d.node_position[d.node[here]]).norm();
  r.states.push_back(next);
  if (inside[size_t(next)]) r.reached = true;
  if (!settings.stop && inside[size_t(next)]) {
    r.success = true;
    if (!settings.full_budget) return false;
  }
  return true;
}

void CheckTask(const std::vector<const dataset::Dataset*>& scenes, const Task& t, size_t i) {
  MJNAV_CHECK(t.scene >= 0 && t.scene < int(scenes.size()), "task " << i << ": scene " << t.scene << " out of range");
  const dataset::Dataset& d = *scenes[size_t(t.scene)];
  MJNAV_CHECK(t.start >= 0 && t.start < d.num_states() && t.target >= 0 && t.target < d.num_states(),
              "task " << i << ": start " << t.start << " or target " << t.target << " is not a state of " << d.scene
                      << " (" << d.num_states() << " states)");
}

}  // namespace

std::vector<char> SemanticGoalRegion(const dataset::Dataset& d, int label, int semantic_steps) {
  std::vector<int> near = ActionsToAny(d, dataset::CategoryViews(d, SemanticCategories().at(size_t(label))));
  std::vector<char> inside(size_t(d.num_states()), 0);
  for (int s = 0; s < d.num_states(); ++s) inside[size_t(s)] = near[s] >= 0 && near[s] <= semantic_steps;
  return inside;
}

TaskGoals::TaskGoals(const std::vector<const dataset::Dataset*>& scenes, const EpisodeSettings& settings)
    : scenes_(scenes), settings_(settings) {}

const TargetDistances& TaskGoals::Distances(const Task& t) {
  const auto key = Key(t);
  auto it = distances_.find(key);
  if (it != distances_.end()) return it->second;
  const dataset::Dataset& d = *scenes_[size_t(t.scene)];
  if (t.goal_label < 0)
    return distances_.emplace(key, TargetDistances{GeodesicTo(d, d.node[t.target]), ActionsTo(d, t.target)}).first->second;
  const std::vector<char>& inside = Region(t);
  std::vector<int> states, nodes;
  for (int s = 0; s < d.num_states(); ++s)
    if (inside[size_t(s)]) states.push_back(s), nodes.push_back(d.node[s]);
  return distances_.emplace(key, TargetDistances{GeodesicToAny(d, nodes), ActionsToAny(d, states)}).first->second;
}

const std::vector<char>& TaskGoals::Region(const Task& t) {
  const auto key = Key(t);
  auto it = regions_.find(key);
  if (it == regions_.end()) it = regions_.emplace(key, GoalRegionStates(*scenes_[size_t(t.scene)], t, settings_)).first;
  return it->second;
}

std::string ReplayDifference(const std::vector<const dataset::Dataset*>& scenes, const EpisodeResult& recorded,
                             const EpisodeSettings& settings, TaskGoalsCache& cache) {
  const Task& t = recorded.task;
  CheckTask(scenes, t, 0);
  if (!cache.goals) cache.goals = std::make_shared<TaskGoals>(scenes, settings);
  const dataset::Dataset& d = *scenes[size_t(t.scene)];
  const std::vector<char>& inside = cache.goals->Region(t);
  const bool allow_stop = settings.stop && !settings.full_budget;
  if (int(recorded.actions.size()) > settings.max_steps)
    return std::to_string(recorded.actions.size()) + " actions, more than max_steps " + std::to_string(settings.max_steps);
  EpisodeResult r;
  bool going = BeginEpisode(r, t, d, cache.goals->Distances(t), inside, settings);
  for (size_t k = 0; k < recorded.actions.size(); ++k) {
    const int a = recorded.actions[k];
    if (!going) return "action " + std::to_string(k) + ": the episode had ended before it";
    const int here = r.states.back();
    bool all_collide = true;
    for (int m = 0; m < kStop; ++m) all_collide = all_collide && d.next[here][m] < 0;
    if (a == kStop && !allow_stop && !all_collide)
      return "action " + std::to_string(k) + ": stop, which this bench never takes (stop off) while a move is possible";
    if (a != kStop && d.next[here][a] < 0)
      return "action " + std::to_string(k) + ": action " + std::to_string(a) + " collides from state " +
             std::to_string(here) + " (the episode would have taken another)";
    going = TakeAction(r, d, inside, a, settings);
  }
  if (going && int(recorded.actions.size()) < settings.max_steps)
    return "it ends after " + std::to_string(recorded.actions.size()) + " actions, before a stop, the goal or max_steps";
  if (r.states != recorded.states) return "states: not those its actions lead to";
  if (r.success != recorded.success) return std::string("success: ") + (recorded.success ? "true" : "false") + ", its actions give the other";
  if (r.stopped != recorded.stopped) return "stopped: not what its actions give";
  if (r.reached != recorded.reached) return "reached: not what its actions give";
  if (r.path_m != recorded.path_m) return "path_m: " + std::to_string(recorded.path_m) + ", its actions give " + std::to_string(r.path_m);
  if (r.geodesic_m != recorded.geodesic_m) return "geodesic_m: not the scene's geodesic distance";
  if (r.shortest_actions != recorded.shortest_actions) return "shortest_actions: not the scene's fewest actions";
  // A step can meet each of the six moves collide at most once before it moves or stops.
  if (recorded.collisions > int(kStop) * int(recorded.actions.size()))
    return "collisions: " + std::to_string(recorded.collisions) + ", more than 6 per action";
  return "";
}

std::vector<EpisodeResult> RunEpisodes(const std::vector<const dataset::Dataset*>& scenes,
                                       const std::vector<Task>& tasks, Policy& policy,
                                       const EpisodeSettings& settings, ProgressBar* progress,
                                       const std::vector<size_t>& numbers) {
  MJNAV_CHECK(numbers.empty() || numbers.size() == tasks.size(),
              "RunEpisodes: " << numbers.size() << " task numbers for " << tasks.size() << " tasks");
  std::vector<EpisodeResult> results(tasks.size());
  std::vector<int> prev(tasks.size(), -1);
  std::vector<Rng> rngs;
  std::vector<size_t> active;
  TaskGoals goals(scenes, settings);
  std::vector<const std::vector<char>*> region_of(tasks.size());
  for (size_t i = 0; i < tasks.size(); ++i) {
    const Task& t = tasks[i];
    CheckTask(scenes, t, i);
    region_of[i] = &goals.Region(t);
    rngs.push_back(ChildRng(settings.seed, numbers.empty() ? i : numbers[i]));
    if (BeginEpisode(results[i], t, *scenes[size_t(t.scene)], goals.Distances(t), *region_of[i], settings))
      active.push_back(i);
  }
  for (int step = 0; step < settings.max_steps && !active.empty(); ++step) {
    std::vector<PolicyQuery> queries;
    for (size_t i : active)
      queries.push_back({tasks[i].scene, results[i].states.back(), tasks[i].target, prev[i], tasks[i].goal_label, int(i), step});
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
      int chosen = kStop;
      for (int a : PreferenceOrder(probs[q], policy.stochastic(), allow_stop, rngs[i])) {
        if (a == kStop) break;
        if (d.next[r.states.back()][a] >= 0) {
          chosen = a;
          break;
        }
        ++r.collisions;  // preferred, but it collides: the next preference instead
      }
      prev[i] = chosen;
      if (TakeAction(r, d, inside, chosen, settings)) still.push_back(i);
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
