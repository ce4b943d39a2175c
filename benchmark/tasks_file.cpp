#include "benchmark/tasks_file.h"

#include <algorithm>
#include <map>

#include "benchmark/task_sampler.h"

namespace mjnav::benchmark {

Json TasksJson(const std::vector<Task>& tasks, const std::vector<std::string>& names,
               const std::vector<const dataset::Dataset*>& scenes, const std::string& suite) {
  Json list = Json::array();
  for (const auto& t : tasks) {
    Json task = {{"scene", names[t.scene]}, {"group", t.group}, {"start", t.start}, {"target", t.target},
                 {"start_name", scenes[t.scene]->name[t.start]}, {"target_name", scenes[t.scene]->name[t.target]}};
    if (t.goal_label >= 0) task["goal"] = SemanticCategories()[size_t(t.goal_label)];
    list.push_back(task);
  }
  Json hashes = Json::object();
  for (size_t k = 0; k < names.size(); ++k) hashes[names[k]] = scenes[k]->scene_hash;
  return {{"format", "mjnav-tasks"}, {"suite", suite}, {"scene_hash", hashes}, {"tasks", list}};
}

namespace {

// The suite a parsed tasks.json names (cross-scene when it does not say).
std::string SuiteOf(const JsonField& root) {
  if (!root.Has("suite")) return "cross-scene";
  const std::string suite = root["suite"].String();
  const auto& known = SuiteNames();
  if (std::find(known.begin(), known.end(), suite) == known.end())
    root["suite"].Fail("'" + suite + "' is not a suite (cross-scene, cross-target, reversed, semantic, trained)");
  return suite;
}

}  // namespace

std::string TasksFileSuite(const std::string& file) {
  Json j = ReadJsonFile(file);
  return SuiteOf(JsonField(j, file));
}

std::vector<Task> ReadTasksFile(const std::string& file, const std::vector<std::string>& names,
                                const std::vector<const dataset::Dataset*>& scenes) {
  Json j = ReadJsonFile(file);
  JsonField root(j, file);
  std::map<std::string, int> index;
  for (size_t k = 0; k < names.size(); ++k) index[names[k]] = int(k);
  JsonField hashes = root["scene_hash"];
  std::vector<Task> tasks;
  JsonField list = root["tasks"];
  if (list.Size() == 0) list.Fail("has no tasks");
  const bool semantic = SuiteOf(root) == "semantic";
  for (size_t i = 0; i < list.Size(); ++i) {
    JsonField t = list[i];
    std::string scene = t["scene"].String();
    if (!index.count(scene)) t["scene"].Fail("'" + scene + "' is not one of the split's scenes for this suite");
    const dataset::Dataset& d = *scenes[index[scene]];
    if (hashes[scene].String() != d.scene_hash)
      hashes[scene].Fail("is " + hashes[scene].String() + ", the data's " + d.scene + " has " + d.scene_hash +
                         " (the tasks were made for another dataset)");
    const int start = t["start"].Int(), target = t["target"].Int();
    const std::string states = " is out of range (" + std::to_string(d.num_states()) + " states)";
    if (start < 0 || start >= d.num_states()) t["start"].Fail(std::to_string(start) + states);
    if (target < 0 || target >= d.num_states()) t["target"].Fail(std::to_string(target) + states);
    int label = -1;
    if (t.Has("goal")) {
      const auto& labels = SemanticCategories();
      auto it = std::find(labels.begin(), labels.end(), t["goal"].String());
      if (it == labels.end()) t["goal"].Fail("'" + t["goal"].String() + "' is not a semantic goal label");
      label = int(it - labels.begin());
    }
    // A semantic task is scored against its label's views: without one it cannot be scored.
    if (semantic && label < 0) t.Fail("a semantic task needs a 'goal' label");
    if (!semantic && label >= 0) t["goal"].Fail("only semantic tasks have a goal label");
    tasks.push_back({index[scene], start, target, t["group"].String(), label});
  }
  return tasks;
}

}  // namespace mjnav::benchmark
