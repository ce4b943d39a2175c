#include "agent/actor_critic/training_envs.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "benchmark/scene_graph.h"
#include "benchmark/task_sampler.h"
#include "core/error.h"

namespace mjnav::agent {

TrainingEnvs::TrainingEnvs(std::vector<const dataset::Dataset*> scenes, const std::vector<std::vector<int>>& targets,
                           const RewardSettings& settings, int count)
    : scenes_(std::move(scenes)), settings_(settings) {
  MJNAV_CHECK(count >= 1, "training environments: " << count << " is not positive");
  MJNAV_CHECK(targets.size() == scenes_.size(), "training environments: targets for " << targets.size()
                                                                                      << " scenes, " << scenes_.size() << " scenes");
  labels_.stop_in_goal_region = settings.stop_in_goal_region;
  labels_.stop_region = settings.region;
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
      for (int s = 0; s < d.num_states(); ++s)
        goal.inside[size_t(s)] = settings.region.Contains(d, s, g);
      if (Complete(d, goal)) goals_.push_back(std::move(goal));
    }
  }
  MJNAV_CHECK(!goals_.empty(), "training environments: no target can be reached from another state");
  envs_.resize(size_t(count));
}

TrainingEnvs::TrainingEnvs(std::vector<const dataset::Dataset*> scenes, const RewardSettings& settings, int count)
    : scenes_(std::move(scenes)), settings_(settings) {
  MJNAV_CHECK(count >= 1, "training environments: " << count << " is not positive");
  labels_.stop_in_goal_region = settings.stop_in_goal_region;
  const auto& categories = benchmark::SemanticCategories();
  for (size_t k = 0; k < scenes_.size(); ++k) {
    const dataset::Dataset& d = *scenes_[k];
    for (size_t c = 0; c < categories.size(); ++c) {
      const std::vector<int> views = dataset::CategoryViews(d, categories[c]);
      if (views.empty()) continue;
      Goal goal;
      goal.scene = int(k);
      goal.label = int(c);
      goal.target = views.front();
      goal.steps = benchmark::ActionsToAny(d, views, &goal.nearest);
      goal.geodesic.assign(size_t(d.num_nodes()), std::numeric_limits<double>::infinity());
      std::set<int> nodes;
      for (int v : views) nodes.insert(d.node[v]);
      for (int n : nodes) {
        const std::vector<double> to = benchmark::GeodesicTo(d, n);
        for (size_t i = 0; i < to.size(); ++i) goal.geodesic[i] = std::min(goal.geodesic[i], to[i]);
      }
      goal.inside.resize(size_t(d.num_states()));
      for (int s = 0; s < d.num_states(); ++s)
        goal.inside[size_t(s)] = goal.steps[s] >= 0 && goal.steps[s] <= settings.semantic_steps;
      if (Complete(d, goal)) goals_.push_back(std::move(goal));
    }
  }
  MJNAV_CHECK(!goals_.empty(), "training environments: no training scene has target views of "
                                   << benchmark::SemanticCategoryList()
                                   << " (label goals need them)");
  envs_.resize(size_t(count));
}

bool TrainingEnvs::Complete(const dataset::Dataset& d, Goal& goal) const {
  const int n = d.num_states();
  const bool label = goal.label >= 0;
  std::vector<int> region;
  goal.optimal.assign(size_t(n), 0);
  for (int s = 0; s < n; ++s) {
    if (goal.inside[size_t(s)] && goal.steps[s] >= 0) region.push_back(s);
    const bool reaches = goal.steps[s] > 0 || (label && goal.steps[s] == 0);
    if (!label && goal.steps[s] > 0) goal.reach.push_back(s);  // the target itself is added last
    if (label && reaches) goal.reach.push_back(s);
    if (reaches && !goal.inside[size_t(s)]) goal.starts.push_back(s);
    if (goal.steps[s] < 0) continue;
    if (!label) {
      goal.optimal[size_t(s)] = OptimalActions(d, goal.steps, s, goal.target, labels_);
    } else {  // stop where the semantic suite succeeds (at a view with the target label), else closer
      const bool stop_here = labels_.stop_in_goal_region ? bool(goal.inside[size_t(s)]) : goal.steps[s] == 0;
      goal.optimal[size_t(s)] = stop_here ? uint8_t(1u << kStop) : MovesCloser(d, goal.steps, s);
    }
  }
  if (!label && goal.steps[goal.target] == 0) goal.reach.push_back(goal.target);
  if (goal.starts.empty()) goal.starts = goal.reach;  // a target whose region holds every reaching state
  goal.to_region = benchmark::ActionsToAny(d, region);
  return goal.reach.size() > 1;
}

void TrainingEnvs::Begin(Env& env, Rng& rng) {
  const Goal& g = goals_[size_t(UniformInt(rng, int(goals_.size())))];
  const int start = g.starts[size_t(UniformInt(rng, int(g.starts.size())))];
  const dataset::Dataset& d = *scenes_[size_t(g.scene)];
  env.goal = &g;
  const int target = g.label >= 0 ? g.nearest[size_t(start)] : g.target;
  env.obs = {g.scene, start, target, g.label, -1, 0, g.optimal[size_t(start)]};
  env.episode = {};
  env.episode.task = {g.scene, start, target, "train", g.label};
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
  e.obs.optimal = g.optimal[size_t(next)];
  return out;
}

std::array<float, kNumActions> TrainingEnvs::ActionValues(int env) const {
  const Env& e = envs_[size_t(env)];
  const Goal& g = *e.goal;
  const dataset::Dataset& d = *scenes_[size_t(g.scene)];
  const int s = e.obs.state, here = g.to_region[size_t(s)];
  std::array<float, kNumActions> values{};
  for (int a = 0; a < kNumMoves; ++a) {
    const int t = d.next[s][a];
    const int there = t >= 0 ? g.to_region[size_t(t)] : -1;
    values[size_t(a)] = there < 0 || here < 0 ? -1.f : 0.5f * float(here - there);
  }
  values[kStop] = g.inside[size_t(s)] ? 0.5f : -1.f;
  return values;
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
