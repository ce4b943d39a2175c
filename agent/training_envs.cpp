#include "agent/training_envs.h"

#include <cmath>

#include "benchmark/scene_graph.h"
#include "core/error.h"

namespace mjnav::agent {

TrainingEnvs::TrainingEnvs(std::vector<const dataset::Dataset*> scenes, const std::vector<std::vector<int>>& targets,
                           const RewardSettings& settings, int count)
    : scenes_(std::move(scenes)), settings_(settings) {
  MJNAV_CHECK(count >= 1, "training environments: " << count << " is not positive");
  MJNAV_CHECK(targets.size() == scenes_.size(), "training environments: targets for " << targets.size()
                                                                                      << " scenes, " << scenes_.size() << " scenes");
  labels_.stop_in_goal_region = settings.stop_in_goal_region;
  labels_.stop_radius_m = settings.success_distance;
  labels_.stop_angle_deg = settings.success_angle_deg;
  for (size_t k = 0; k < scenes_.size(); ++k) {
    const dataset::Dataset& d = *scenes_[k];
    for (int g : targets[k]) {
      MJNAV_CHECK(g >= 0 && g < d.num_states(), d.scene << ": target state " << g << " out of range");
      Goal goal;
      goal.scene = int(k);
      goal.target = g;
      goal.steps = benchmark::ActionsTo(d, g);
      goal.geodesic = benchmark::GeodesicTo(d, d.node[g]);
      goal.inside.resize(size_t(d.num_states()));
      std::vector<int>& reach = goal.reach;
      for (int s = 0; s < d.num_states(); ++s) {
        goal.inside[size_t(s)] = benchmark::InGoalRegion(d, s, g, settings.success_distance, settings.success_angle_deg);
        if (goal.steps[s] > 0) reach.push_back(s);  // the target itself is added last
        if (goal.steps[s] > 0 && !goal.inside[size_t(s)]) goal.starts.push_back(s);
      }
      if (goal.steps[g] == 0) reach.push_back(g);
      if (goal.starts.empty()) goal.starts = reach;  // a target whose region holds every reaching state
      if (goal.reach.size() > 1) goals_.push_back(std::move(goal));
    }
  }
  MJNAV_CHECK(!goals_.empty(), "training environments: no target can be reached from another state");
  envs_.resize(size_t(count));
}

void TrainingEnvs::Begin(Env& env, Rng& rng) {
  const Goal& g = goals_[size_t(UniformInt(rng, int(goals_.size())))];
  const int start = g.starts[size_t(UniformInt(rng, int(g.starts.size())))];
  const dataset::Dataset& d = *scenes_[size_t(g.scene)];
  env.goal = &g;
  env.obs = {g.scene, start, g.target, -1, 0, OptimalActions(d, g.steps, start, g.target, labels_)};
  env.episode = {};
  env.episode.task = {g.scene, start, g.target, "train", -1};
  env.episode.states = {start};
  env.episode.geodesic_m = g.geodesic[size_t(d.node[start])];
  env.episode.shortest_actions = g.steps[start];
}

void TrainingEnvs::Restart(Rng& rng) {
  for (Env& e : envs_) Begin(e, rng);
}

int TrainingEnvs::ExpertAction(int env, Rng& rng) const {
  const uint8_t optimal = envs_[size_t(env)].obs.optimal;
  int choices[kNumActions], n = 0;
  for (int a = 0; a < kNumActions; ++a)
    if ((optimal >> a) & 1) choices[n++] = a;
  MJNAV_CHECK(n > 0, "training environment " << env << ": no optimal action");
  return choices[UniformInt(rng, n)];
}

StepOutcome TrainingEnvs::Apply(const Goal& g, int s, int action, int* next) const {
  MJNAV_CHECK(action >= 0 && action < kNumActions, "training environment: action " << action << " out of range");
  const dataset::Dataset& d = *scenes_[size_t(g.scene)];
  StepOutcome out;
  out.reward = settings_.zeta;
  *next = s;
  if (action == kStop) {
    out.done = true;
    out.success = g.inside[size_t(s)];
    if (out.success) out.reward += settings_.success_reward;
    return out;
  }
  const int t = d.next[s][action];
  if (t < 0) {
    out.collided = true;
    out.reward += settings_.collision_reward;
    return out;
  }
  *next = t;
  out.reward += g.geodesic[size_t(d.node[s])] - g.geodesic[size_t(d.node[t])];
  return out;
}

StepOutcome TrainingEnvs::Step(int env, int action, Rng& rng) {
  Env& e = envs_[size_t(env)];
  const Goal& g = *e.goal;
  const dataset::Dataset& d = *scenes_[size_t(g.scene)];
  const int s = e.obs.state;
  int next = s;
  StepOutcome out = Apply(g, s, action, &next);
  benchmark::EpisodeResult& r = e.episode;
  r.actions.push_back(action);
  r.states.push_back(next);
  if (out.collided) ++r.collisions;
  r.path_m += (d.node_position[size_t(d.node[next])] - d.node_position[size_t(d.node[s])]).norm();
  if (!out.done && int(r.actions.size()) >= settings_.max_steps) out.done = true;
  if (out.done) {
    r.success = out.success;
    finished_.push_back(std::move(r));
    Begin(e, rng);
    return out;
  }
  e.obs.state = next;
  e.obs.prev_action = action;
  ++e.obs.step;
  e.obs.optimal = OptimalActions(d, g.steps, next, g.target, labels_);
  return out;
}

TrainingEnvs::Transition TrainingEnvs::SampleTransition(Rng& rng) const {
  const Goal& g = goals_[size_t(UniformInt(rng, int(goals_.size())))];
  Transition t;
  t.scene = g.scene;
  t.target = g.target;
  t.state = g.reach[size_t(UniformInt(rng, int(g.reach.size())))];
  t.action = UniformInt(rng, kNumActions);
  t.reward = Apply(g, t.state, t.action, &t.next).reward;
  return t;
}

std::vector<benchmark::EpisodeResult> TrainingEnvs::TakeFinished() {
  std::vector<benchmark::EpisodeResult> out;
  out.swap(finished_);
  return out;
}

std::vector<std::vector<double>> DiscountedReturns(const std::vector<std::vector<double>>& rewards,
                                                   const std::vector<std::vector<char>>& done,
                                                   const std::vector<double>& bootstrap, double tau) {
  MJNAV_CHECK(rewards.size() == done.size(), "returns: " << rewards.size() << " reward rows, " << done.size() << " done rows");
  std::vector<std::vector<double>> out(rewards.size());
  std::vector<double> next = bootstrap;
  for (size_t t = rewards.size(); t-- > 0;) {
    MJNAV_CHECK(rewards[t].size() == next.size() && done[t].size() == next.size(), "returns: ragged rows");
    out[t].resize(next.size());
    for (size_t e = 0; e < next.size(); ++e) {
      out[t][e] = rewards[t][e] + (done[t][e] ? 0.0 : tau * next[e]);
      next[e] = out[t][e];
    }
  }
  return out;
}

}  // namespace mjnav::agent
