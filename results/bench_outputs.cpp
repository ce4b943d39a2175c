#include "results/bench_outputs.h"

#include <algorithm>
#include <cstdio>

#include "benchmark/task_sampler.h"
#include "core/atomic_file.h"
#include "results/curves.h"
#include "results/tables.h"
#include "results/svg_plot.h"
#include "results/trajectory_map.h"

namespace mjnav::results {

namespace fs = std::filesystem;

void WriteCurves(const fs::path& out, const std::vector<const dataset::Dataset*>& scenes,
                 const std::vector<AgentEpisodes>& agents, const CurveSettings& settings) {
  std::vector<double> budgets, thresholds;
  for (int t = 1; t <= settings.max_steps; ++t) budgets.push_back(t);
  for (int k = 1; k <= 12; ++k) thresholds.push_back(0.25 * k);
  std::vector<Curve> by_budget, by_threshold;
  for (const auto& a : agents) {
    std::vector<std::vector<double>> runs;
    for (const auto& e : a.episodes) runs.push_back(SuccessByBudget(e, settings.max_steps));
    by_budget.push_back(CurveOverRuns(DisplayName(a.agent), budgets, runs));
    runs.clear();
    for (const auto& e : a.full_budget) runs.push_back(SuccessByThreshold(scenes, e, thresholds, settings.angle_deg, settings.heading_test));
    if (!runs.empty()) by_threshold.push_back(CurveOverRuns(DisplayName(a.agent), thresholds, runs));
  }
  WriteFileAtomic(out / "curve_steps.csv", CurvesCsv(by_budget, "max_steps"));
  WriteFileAtomic(out / "curve_steps.svg", LinePlotSvg(by_budget, {settings.title + ": success over the step budget",
                                                                   "step budget (actions)", "success rate (%)"}));
  if (by_threshold.empty()) return;
  const std::string title =
      "Stop off, " + std::to_string(settings.threshold_steps) + " steps: success over the distance threshold";
  WriteFileAtomic(out / "curve_threshold.csv", CurvesCsv(by_threshold, "threshold_m"));
  WriteFileAtomic(out / "curve_threshold.svg",
                  LinePlotSvg(by_threshold, {title, "distance-to-goal threshold (m)", "success rate (%)"}));
}

void WriteMaps(const fs::path& out, const std::vector<const dataset::Dataset*>& scenes,
               const std::vector<std::string>& scene_names, const std::vector<benchmark::Task>& tasks,
               const std::vector<AgentEpisodes>& agents, int count, double goal_radius,
               const std::vector<WallPolygons>* walls) {
  std::vector<size_t> picked;
  std::vector<std::string> groups;
  for (size_t i = 0; i < tasks.size() && int(picked.size()) < count; ++i)
    if (std::find(groups.begin(), groups.end(), tasks[i].group) == groups.end()) {
      groups.push_back(tasks[i].group);
      picked.push_back(i);
    }
  const fs::path dir = out / "maps";
  std::error_code ec;
  if (picked.empty() && !fs::exists(fs::symlink_status(dir, ec))) return;
  EnsureRealDir(dir);  // never a link: the maps of an earlier run are removed from it
  for (const auto& e : fs::directory_iterator(dir))  // maps of an earlier run into the same folder would mislead
    if (e.path().extension() == ".svg" && e.path().filename().string().rfind("task_", 0) == 0) fs::remove(e.path());
  if (picked.empty()) return;
  for (size_t i : picked) {
    const benchmark::Task& t = tasks[i];
    std::vector<AgentPath> paths;
    for (const auto& a : agents) paths.push_back({DisplayName(a.agent), a.episodes[0][i].states, a.episodes[0][i].success});
    MapLabels labels;
    labels.title = scene_names[size_t(t.scene)] + ", task " + std::to_string(i) + " (" + t.group + ")";
    if (t.goal_label >= 0) {
      labels.goal = "nearest view of a " + benchmark::SemanticCategories()[size_t(t.goal_label)];
      labels.goal_radius = 0;
    } else {
      labels.goal = "target view (goal region dashed)";
      labels.goal_radius = goal_radius;
    }
    char name[64];
    std::snprintf(name, sizeof name, "task_%05zu.svg", i);
    const WallPolygons* scene_walls = walls && size_t(t.scene) < walls->size() ? &(*walls)[size_t(t.scene)] : nullptr;
    WriteFileAtomic(dir / name, TrajectoryMapSvg(*scenes[size_t(t.scene)], t, paths, labels, scene_walls));
  }
}

}  // namespace mjnav::results
