#include "benchmark/nav_env.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "benchmark/optimal_moves.h"
#include "core/error.h"

namespace mjnav::benchmark {

NavEnv::NavEnv(std::vector<const dataset::Dataset*> scenes, std::vector<Task> tasks, const NavEnvSettings& settings,
               int num_envs)
    : scenes_(std::move(scenes)), tasks_(std::move(tasks)), settings_(settings), goals_(scenes_, settings.episodes) {
  MJNAV_CHECK(num_envs >= 1 && num_envs <= 65536, "num_envs: must be in [1, 65536], got " << num_envs);
  MJNAV_CHECK(!tasks_.empty(), "tasks: none to run");
  MJNAV_CHECK(!settings_.episodes.full_budget, "full_budget: an environment's episodes end at their goal");
  MJNAV_CHECK(settings_.episodes.max_steps >= 1, "max_steps: must be at least 1, got " << settings_.episodes.max_steps);
  for (size_t i = 0; i < tasks_.size(); ++i) {
    const Task& t = tasks_[i];
    MJNAV_CHECK(t.scene >= 0 && t.scene < int(scenes_.size()), "task " << i << ": scene " << t.scene << " out of range");
    const dataset::Dataset& d = *scenes_[size_t(t.scene)];
    MJNAV_CHECK(t.start >= 0 && t.start < d.num_states() && t.target >= 0 && t.target < d.num_states(),
                "task " << i << ": start " << t.start << " or target " << t.target << " is not a state of " << d.scene
                        << " (" << d.num_states() << " states)");
    region_.push_back(&goals_.Region(t));
    distances_.push_back(&goals_.Distances(t));
    MJNAV_CHECK(settings_.episodes.stop || !(*region_.back())[size_t(t.start)],
                "task " << i << ": starts inside its goal region, which with stop off ends it before an action");
  }
  slots_.resize(size_t(num_envs));
  Reset(settings_.episodes.seed);
}

void NavEnv::Reset(uint64_t seed) {
  seed_ = seed;
  pass_ = 0;
  next_ = tasks_.size();  // the first Begin starts pass 0
  BeginAll();
}

void NavEnv::BeginAll() {
  for (NavEnvSlot& s : slots_) Begin(s);
}

void NavEnv::Begin(NavEnvSlot& slot) {
  if (next_ == tasks_.size()) {
    order_.resize(tasks_.size());
    std::iota(order_.begin(), order_.end(), size_t(0));
    if (settings_.shuffle) {
      Rng rng = ChildRng(seed_, pass_);
      Shuffle(order_, rng);
    }
    ++pass_;
    next_ = 0;
  }
  slot.task = int(order_[next_++]);
  const Task& t = tasks_[size_t(slot.task)];
  const dataset::Dataset& d = *scenes_[size_t(t.scene)];
  const TargetDistances& dist = DistancesOf(slot);
  slot.prev_action = -1;
  slot.episode = {};
  slot.episode.task = t;
  slot.episode.states = {t.start};
  slot.episode.geodesic_m = dist.geodesic[size_t(d.node[t.start])];
  slot.episode.shortest_actions = dist.actions[size_t(t.start)];
  slot.episode.reached = (*region_[size_t(slot.task)])[size_t(t.start)];
  slot.geodesic_m = slot.episode.geodesic_m;
  slot.reward = 0;
  slot.terminated = slot.truncated = slot.collided = false;
  slot.began = true;
  slot.rng = ChildRng(settings_.episodes.seed, (pass_ - 1) * tasks_.size() + size_t(slot.task));
}

void NavEnv::Step(const int64_t* actions) {
  for (size_t e = 0; e < slots_.size(); ++e)
    MJNAV_CHECK(actions[e] >= 0 && actions[e] < kNumActions,
                "action " << actions[e] << " for environment " << e << " is not in 0.." << kNumActions - 1);
  for (size_t e = 0; e < slots_.size(); ++e) {
    if (slots_[e].ended()) {
      Begin(slots_[e]);
    } else {
      Take(slots_[e], int(actions[e]), 0);
    }
  }
}

void NavEnv::StepPreferences(const float* probabilities, bool stochastic) {
  for (size_t e = 0; e < slots_.size(); ++e)
    CheckActionProbabilities(probabilities + e * kNumActions, "", "environment " + std::to_string(e));
  for (size_t e = 0; e < slots_.size(); ++e) {
    NavEnvSlot& s = slots_[e];
    if (s.ended()) {
      Begin(s);
      continue;
    }
    ActionProbabilities p;
    std::copy(probabilities + e * kNumActions, probabilities + (e + 1) * kNumActions, p.begin());
    const dataset::Dataset& d = *scenes_[size_t(s.episode.task.scene)];
    int chosen = kStop, fallbacks = 0;  // as RunEpisodes chooses
    for (int a : PreferenceOrder(p, stochastic, settings_.episodes.stop, s.rng)) {
      if (a == kStop) break;
      if (d.next[s.state()][a] >= 0) {
        chosen = a;
        break;
      }
      ++fallbacks;
    }
    Take(s, chosen, fallbacks);
  }
}

void NavEnv::Take(NavEnvSlot& s, int a, int fallbacks) {
  const RewardTerms& terms = settings_.reward;
  const bool stop_on = settings_.episodes.stop;
  const dataset::Dataset& d = *scenes_[size_t(s.episode.task.scene)];
  const std::vector<char>& inside = *region_[size_t(s.task)];
  const std::vector<double>& geodesic = DistancesOf(s).geodesic;
  EpisodeResult& r = s.episode;
  const int here = s.state();
  int there = here;
  s.began = false;
  s.collided = fallbacks > 0;
  r.collisions += fallbacks;
  s.reward = terms.step + (fallbacks > 0 ? terms.collision : 0.0);
  r.actions.push_back(a);
  if (a == kStop) {
    if (stop_on || fallbacks > 0) {  // with stop off only when every move collides, as in bench
      r.stopped = true;
      r.success = inside[size_t(here)];
      s.terminated = true;
    }
  } else if (d.next[here][a] < 0) {
    s.collided = true;
    ++r.collisions;
    s.reward += terms.collision;
  } else {
    there = d.next[here][a];
    r.path_m += (d.node_position[d.node[there]] - d.node_position[d.node[here]]).norm();
    const double before = geodesic[size_t(d.node[here])], after = geodesic[size_t(d.node[there])];
    if (std::isfinite(before) && std::isfinite(after)) s.reward += terms.progress * (before - after);
    if (inside[size_t(there)]) r.reached = true;
    if (!stop_on && inside[size_t(there)]) r.success = s.terminated = true;
  }
  r.states.push_back(there);
  s.geodesic_m = geodesic[size_t(d.node[there])];
  s.prev_action = a;
  if (r.success) s.reward += terms.success;
  s.truncated = !s.terminated && int(r.actions.size()) >= settings_.episodes.max_steps;
}

uint8_t NavEnv::OptimalActions(int env) const {
  const NavEnvSlot& s = slots_[size_t(env)];
  if (s.ended()) return 0;  // its next action is ignored
  if (settings_.episodes.stop && Inside(env)) return uint8_t(1u << kStop);
  const std::vector<int>& steps = DistancesOf(s).actions;
  if (steps[size_t(s.state())] <= 0) return 0;
  return MovesCloser(*scenes_[size_t(s.episode.task.scene)], steps, s.state());
}

uint8_t NavEnv::ActionMask(int env) const {
  const NavEnvSlot& s = slots_[size_t(env)];
  const dataset::Dataset& d = *scenes_[size_t(s.episode.task.scene)];
  uint8_t mask = settings_.episodes.stop ? uint8_t(1u << kStop) : 0;
  for (int a = 0; a < kNumMoves; ++a)
    if (d.next[s.state()][a] >= 0) mask |= uint8_t(1u << a);
  return mask;
}

bool NavEnv::Inside(int env) const {
  const NavEnvSlot& s = slots_[size_t(env)];
  return (*region_[size_t(s.task)])[size_t(s.state())];
}

}  // namespace mjnav::benchmark
