#include "python/env_columns.h"

#include "benchmark/metrics.h"
#include "core/error.h"

namespace mjnav::python {

int64_t Column::RowElements() const {
  int64_t n = 1;
  for (int64_t d : row_shape) n *= d;
  return n;
}

size_t Column::ItemBytes() const {
  switch (dtype) {
    case '?': case 'B': return 1;
    case 'i': case 'f': return 4;
    default: return 8;
  }
}

int StepColumns::Add(const std::string& name, char dtype, std::vector<int64_t> row_shape, Part part) {
  columns_.push_back({name, dtype, std::move(row_shape), part, nullptr});
  return int(columns_.size()) - 1;
}

StepColumns::StepColumns(const dataset::ViewGather& g, bool label_goals) {
  const int64_t k = g.k(), h = g.height(), w = g.width();
  const dataset::Modalities& m = g.modalities();
  using P = Part;
  if (m.rgb) at_.rgb = Add("rgb", 'B', {k, h, w, 3}, P::kObservation);
  if (m.depth) at_.depth = Add("depth", 'f', {k, h, w}, P::kObservation);
  if (m.semantic) at_.semantic = Add("semantic", 'i', {k, h, w}, P::kObservation);
  if (label_goals) {
    at_.goal_label = Add("goal_label", 'q', {}, P::kObservation);
  } else {
    if (m.rgb) at_.target_rgb = Add("target_rgb", 'B', {h, w, 3}, P::kObservation);
    if (m.depth) at_.target_depth = Add("target_depth", 'f', {h, w}, P::kObservation);
    if (m.semantic) at_.target_semantic = Add("target_semantic", 'i', {h, w}, P::kObservation);
  }
  at_.prev_action = Add("prev_action", 'q', {}, P::kObservation);
  at_.reward = Add("reward", 'd', {}, P::kStep);
  at_.terminated = Add("terminated", '?', {}, P::kStep);
  at_.truncated = Add("truncated", '?', {}, P::kStep);
  at_.success = Add("success", '?', {}, P::kInfo);
  at_.collision = Add("collision", '?', {}, P::kInfo);
  at_.stopped = Add("stopped", '?', {}, P::kInfo);
  at_.episode_start = Add("episode_start", '?', {}, P::kInfo);
  at_.geodesic_m = Add("geodesic_m", 'd', {}, P::kInfo);
  at_.shortest_m = Add("shortest_m", 'd', {}, P::kInfo);
  at_.path_m = Add("path_m", 'd', {}, P::kInfo);
  at_.spl = Add("spl", 'd', {}, P::kInfo);
  at_.spl_actions = Add("spl_actions", 'd', {}, P::kInfo);
  at_.scene = Add("scene", 'q', {}, P::kInfo);
  at_.state = Add("state", 'q', {}, P::kInfo);
  at_.target = Add("target", 'q', {}, P::kInfo);
  at_.task = Add("task", 'q', {}, P::kInfo);
  at_.step = Add("step", 'q', {}, P::kInfo);
  at_.shortest_actions = Add("shortest_actions", 'q', {}, P::kInfo);
  at_.collisions = Add("collisions", 'q', {}, P::kInfo);
  at_.optimal_actions = Add("optimal_actions", '?', {kNumActions}, P::kInfo);
  at_.action_mask = Add("action_mask", '?', {kNumActions}, P::kInfo);
}

void StepColumns::Fill(const benchmark::NavEnv& env, const dataset::ViewGather& g) {
  for (const Column& c : columns_) MJNAV_CHECK(c.data, "step columns: no memory for " << c.name);
  for (size_t e = 0; e < size_t(env.size()); ++e) {
    const benchmark::NavEnvSlot& s = env.slot(int(e));
    const benchmark::EpisodeResult& r = s.episode;
    const benchmark::Task& t = r.task;
    g.Node(t.scene, s.state(), RowOrNull<uint8_t>(at_.rgb, e), RowOrNull<float>(at_.depth, e),
           RowOrNull<int32_t>(at_.semantic, e));
    if (at_.goal_label >= 0) {
      *Row<int64_t>(at_.goal_label, e) = t.goal_label;
    } else {
      g.One(t.scene, t.target, RowOrNull<uint8_t>(at_.target_rgb, e), RowOrNull<float>(at_.target_depth, e),
            RowOrNull<int32_t>(at_.target_semantic, e));
    }
    *Row<int64_t>(at_.prev_action, e) = s.prev_action;
    *Row<double>(at_.reward, e) = s.reward;
    *Row<bool>(at_.terminated, e) = s.terminated;
    *Row<bool>(at_.truncated, e) = s.truncated;
    *Row<bool>(at_.success, e) = r.success;
    *Row<bool>(at_.collision, e) = s.collided;
    *Row<bool>(at_.stopped, e) = r.stopped;
    *Row<bool>(at_.episode_start, e) = s.began;
    *Row<double>(at_.geodesic_m, e) = s.geodesic_m;
    *Row<double>(at_.shortest_m, e) = r.geodesic_m;
    *Row<double>(at_.path_m, e) = r.path_m;
    double spl = 0, spl_actions = 0;
    if (s.ended() && r.success) {  // the bench's definitions (benchmark/metrics.h) on this one episode
      const benchmark::Scores one = benchmark::Score({r});
      spl = one.spl_metric, spl_actions = one.spl_actions;
    }
    *Row<double>(at_.spl, e) = spl;
    *Row<double>(at_.spl_actions, e) = spl_actions;
    *Row<int64_t>(at_.scene, e) = t.scene;
    *Row<int64_t>(at_.state, e) = s.state();
    *Row<int64_t>(at_.target, e) = t.target;
    *Row<int64_t>(at_.task, e) = s.task;
    *Row<int64_t>(at_.step, e) = s.steps();
    *Row<int64_t>(at_.shortest_actions, e) = r.shortest_actions;
    *Row<int64_t>(at_.collisions, e) = r.collisions;
    const uint8_t optimal = env.OptimalActions(int(e)), mask = env.ActionMask(int(e));
    bool* o = Row<bool>(at_.optimal_actions, e);
    bool* k = Row<bool>(at_.action_mask, e);
    for (int a = 0; a < kNumActions; ++a) o[a] = (optimal >> a) & 1, k[a] = (mask >> a) & 1;
  }
}

}  // namespace mjnav::python
