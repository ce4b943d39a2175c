#include "benchmark/episode_records.h"

#include "core/nav_graph.h"

namespace mjnav::benchmark {

Json EpisodeRecord(const EpisodeResult& e, size_t task_index) {
  // nlohmann writes doubles with max_digits10 digits, so path_m and geodesic_m read back exactly.
  return {{"task", task_index},         {"actions", e.actions},     {"states", e.states},
          {"success", e.success},       {"stopped", e.stopped},     {"reached", e.reached},
          {"collisions", e.collisions}, {"path_m", e.path_m},       {"geodesic_m", e.geodesic_m},
          {"shortest_actions", e.shortest_actions}};
}

EpisodeResult ReadEpisodeRecord(const JsonField& record, const std::vector<Task>& tasks,
                                const std::vector<const dataset::Dataset*>& scenes, size_t* task_index) {
  record.AllowOnly({"task", "actions", "states", "success", "stopped", "reached", "collisions", "path_m",
                    "geodesic_m", "shortest_actions"});
  EpisodeResult e;
  *task_index = size_t(record["task"].Int(0, int64_t(tasks.size()) - 1));
  e.task = tasks[*task_index];
  const int states = scenes[size_t(e.task.scene)]->num_states();
  const JsonField actions = record["actions"], visited = record["states"];
  // bench's --max-steps is at most this: a longer record is refused before it is read.
  constexpr size_t kMaxActions = 100000;
  if (actions.Size() > kMaxActions)
    actions.Fail(std::to_string(actions.Size()) + " actions, more than any bench takes (" + std::to_string(kMaxActions) + ")");
  for (size_t k = 0; k < actions.Size(); ++k) e.actions.push_back(actions[k].Int(0, kNumActions - 1));
  for (size_t k = 0; k < visited.Size(); ++k) e.states.push_back(visited[k].Int(0, states - 1));
  if (e.states.size() != e.actions.size() + 1 || e.states.front() != e.task.start)
    record["states"].Fail("expected the start state " + std::to_string(e.task.start) + " and one state per action (" +
                          std::to_string(e.actions.size()) + " actions)");
  e.success = record["success"].Bool();
  e.stopped = record["stopped"].Bool();
  e.reached = record["reached"].Bool();
  e.collisions = record["collisions"].Int(0);
  e.path_m = record["path_m"].NonNegativeNumber();
  e.geodesic_m = record["geodesic_m"].NonNegativeNumber();
  e.shortest_actions = record["shortest_actions"].Int(0);
  return e;
}

}  // namespace mjnav::benchmark
